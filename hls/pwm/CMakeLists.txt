# pwm: C simulation against the refmodel (CTest hls.csim.pwm, label hls).
nf_hls_csim(pwm SOURCES pwm.cpp pwm_test.cpp LIBS nf::refmodel TIMEOUT 120)
target_include_directories(hls_csim_pwm PRIVATE ${PROJECT_SOURCE_DIR})
