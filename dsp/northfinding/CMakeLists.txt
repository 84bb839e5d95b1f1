# North-finding solvers, dwell preprocessing, Allan variance (no I/O).
