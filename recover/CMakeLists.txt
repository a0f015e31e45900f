# recover: stress histories by superposition (MAM, MDM, QSR).
add_library(flexstress_recover recover_run.cpp superposition.cpp)
add_library(flexstress::recover ALIAS flexstress_recover)
target_link_libraries(flexstress_recover PUBLIC flexstress::common Eigen3::Eigen)

add_executable(flexstress-recover main.cpp)
target_link_libraries(flexstress-recover PRIVATE flexstress::recover CLI11::CLI11)
