# The northfinder command.
