# recover: stress histories at points by superposition (MAM, MDM, QSR) and from nodal-beam states.
add_library(flexstress_recover chunked_superposition.cpp fatigue.cpp gemm.cpp hot_spots.cpp model_adequacy.cpp rainflow.cpp nodal_recovery.cpp point_weights.cpp recover_run.cpp solid_points.cpp
            stress_measures.cpp superposition.cpp)
add_library(flexstress::recover ALIAS flexstress_recover)
target_link_libraries(flexstress_recover PUBLIC flexstress::common flexstress::fem Eigen3::Eigen PRIVATE BLAS::BLAS)

add_executable(flexstress-recover main.cpp)
target_link_libraries(flexstress-recover PRIVATE flexstress::recover CLI11::CLI11)
