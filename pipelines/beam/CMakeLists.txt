# The beam example's closed-form reference (continuum Euler-Bernoulli beam), for tests and the demo.
add_library(flexstress_beam_exact exact/simply_supported_beam.cpp)
add_library(flexstress::beam_exact ALIAS flexstress_beam_exact)
target_include_directories(flexstress_beam_exact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexstress_beam_exact PUBLIC Eigen3::Eigen)

add_executable(flexstress-beam-exact exact/exact_main.cpp)
target_link_libraries(flexstress-beam-exact PRIVATE flexstress::beam_exact flexstress::common CLI11::CLI11)
