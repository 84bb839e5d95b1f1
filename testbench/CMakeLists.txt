# Verilator testbenches, one per RTL block (each against its refmodel, bit for bit), on the shared
# base in common/.
add_subdirectory(common)
add_subdirectory(encoder)
add_subdirectory(motor)
add_subdirectory(serial)
