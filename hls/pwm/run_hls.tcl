# Vitis HLS flow of the pwm kernel (vendor tool, not run in CI, not run for this repository yet):
#   cd hls/pwm && vitis_hls -f run_hls.tcl
# csim runs pwm_test.cpp against the refmodel (same test as CTest hls.csim.pwm), csynth targets
# xc7a35t at 10 ns, cosim replays the C test bench on the generated RTL.
# The repository root is the include root of the kernel and of its test.
set root [file normalize [file join [file dirname [info script]] .. ..]]
set cflags "-std=c++17 -I${root} -I${root}/hls/include -DNF_HLS_USE_AP_TYPES"

open_project -reset proj_pwm
set_top pwm
add_files pwm.cpp -cflags $cflags
add_files -tb pwm_test.cpp -cflags $cflags
add_files -tb ${root}/refmodel/motor/pwm.cpp -cflags $cflags

open_solution -reset solution1 -flow_target vivado
set_part xc7a35ticsg324-1L
create_clock -period 10 -name default

csim_design -argv 200000
csynth_design
cosim_design -argv 20000
exit
