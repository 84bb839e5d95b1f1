# North-finding solvers, dwell preprocessing, Allan variance (no I/O).
add_library(nf_dsp_northfinding STATIC
  paper_formulas.cpp
  plan.cpp
  general_solver.cpp
  installation_calibration.cpp
  detail/solver_problem.cpp
  detail/solver_model.cpp
  detail/heading_search.cpp
  detail/levenberg_marquardt.cpp
  detail/solution_choice.cpp
  robust_mean.cpp
  sample_log_check.cpp
  dwell.cpp
  allan.cpp
  allan_figures.cpp
  drift_noise.cpp)
add_library(nf::dsp_northfinding ALIAS nf_dsp_northfinding)
target_link_libraries(nf_dsp_northfinding PUBLIC nf::dsp_math PRIVATE nf::options)
