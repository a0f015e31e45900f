# fea: beam-frame body models, normal modes and stress influence coefficients.
add_library(flexstress_fea
  assembly.cpp beam_element.cpp beam_model.cpp cholmod_solver.cpp fea_run.cpp load_vectors.cpp
  modal_analysis.cpp static_solution.cpp)
add_library(flexstress::fea ALIAS flexstress_fea)
target_link_libraries(flexstress_fea PUBLIC flexstress::common Eigen3::Eigen PRIVATE SuiteSparse::CHOLMOD)

add_executable(flexstress-fea main.cpp)
target_link_libraries(flexstress-fea PRIVATE flexstress::fea CLI11::CLI11)
