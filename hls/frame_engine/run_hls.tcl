# Vitis HLS flow of the frame_engine kernel (vendor tool, not run in CI):
#   cd hls/frame_engine && vitis_hls -f run_hls.tcl
# csim runs frame_engine_test.cpp against the refmodel (the same test as CTest hls.csim.frame_engine), csynth
# targets xc7a35t at 10 ns, cosim replays the C test bench on the generated RTL.
# The repository root is the include root of the kernel and of its test.
set root [file normalize [file join [file dirname [info script]] .. ..]]
set cflags "-std=c++17 -I${root} -I${root}/hls/include -I${root}/hls/frame_asm -DNF_HLS_USE_AP_TYPES"

open_project -reset proj_frame_engine
set_top frame_engine
add_files frame_engine.cpp -cflags $cflags
add_files -tb frame_engine_test.cpp -cflags $cflags
add_files -tb ${root}/testbench/common/options.cpp -cflags $cflags
add_files -tb ${root}/refmodel/serial/frame_asm.cpp -cflags $cflags
add_files -tb ${root}/refmodel/serial/frame_engine.cpp -cflags $cflags
add_files -tb ${root}/sim/sensor_frames.cpp -cflags $cflags

open_solution -reset solution1 -flow_target vivado
set_part xc7a35ticsg324-1L
create_clock -period 10 -name default

csim_design -argv "--samples 300000"
csynth_design
cosim_design -argv "--samples 3000"
exit
