# Verilator testbenches, one per RTL block (each against its refmodel, bit for bit), on the shared
# base in common/. The SystemC virtual platform, a product feature, is vp/ at the top.
# common/ (nf::tb) is added from the top, before hls/ whose C-simulation tests use it too.
nf_add_block_subdirectories(EXCEPT common)
