# Test suite: one executable per stage, sharing tests/support.
add_library(flexstress_test_support STATIC support/test_support.cpp support/fourbar_reference.cpp
            sim/multibody_fixtures.cpp)
target_include_directories(flexstress_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flexstress_test_support PUBLIC GTest::gtest Eigen3::Eigen flexstress::sim flexstress::fea flexstress::fem)
target_compile_definitions(flexstress_test_support PUBLIC FLEXSTRESS_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                           FLEXSTRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(flexstress_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE flexstress_test_support GTest::gtest_main flexstress::fem flexstress::fea
                        flexstress::sim flexstress::recover flexstress::beam_exact)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

flexstress_test(common_tests common/toml_table_test.cpp common/toml_overrides_test.cpp common/files_test.cpp
                common/corrupt_files_test.cpp)
flexstress_test(fem_tests fem/beam_frequencies_test.cpp fem/static_test.cpp fem/corotational_beam_test.cpp
                fem/solid_element_test.cpp fem/solid_model_test.cpp fem/nafems_test.cpp fem/element_batches_test.cpp
                fem/mode_signs_test.cpp fem/corotational_beam_3d_test.cpp)
target_link_libraries(fem_tests PRIVATE OpenMP::OpenMP_CXX)  # element_batches_test runs the loop in parallel
flexstress_test(recover_tests recover/identities_test.cpp recover/axial_indicator_test.cpp recover/stiffened_beam_column_test.cpp
                recover/solid_recovery_test.cpp recover/stress_measures_test.cpp recover/fatigue_test.cpp
                recover/full_field_test.cpp recover/hotspot_window_test.cpp)
add_dependencies(recover_tests flexstress-fea flexstress-sim flexstress-recover)
flexstress_test(sim_tests sim/fourbar_reference_test.cpp sim/multibody_rigid_test.cpp sim/multibody_flexible_test.cpp
                sim/multibody_extremes_test.cpp sim/multibody_joints_test.cpp
                sim/inertia_invariants_test.cpp sim/nodal_beam_dynamics_test.cpp sim/stiffened_body_test.cpp
                sim/load_breakpoints_test.cpp sim/step_control_test.cpp sim/initial_state_test.cpp
                sim/sparse_jacobian_test.cpp sim/static_preload_test.cpp sim/spatial_nodal_beam_test.cpp
                sim/generalized_alpha_test.cpp)
add_dependencies(sim_tests flexstress-sim)
flexstress_test(pipeline_tests pipeline/beam_exact_test.cpp pipeline/bad_input_test.cpp pipeline/fourbar_trajectory_test.cpp
                pipeline/fourbar_methods_test.cpp pipeline/variants_test.cpp pipeline/fourbar_stiffening_test.cpp
                pipeline/solid_beam_test.cpp pipeline/solid_bad_input_test.cpp pipeline/one_run_fea_test.cpp
                pipeline/reliability_test.cpp pipeline/linear_range_test.cpp)
# The tools must exist before the CLI tests run.
add_dependencies(pipeline_tests flexstress-fea flexstress-sim flexstress-recover flexstress-beam-exact)

add_test(NAME pipeline.incremental_reruns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/incremental_test.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The four-bar with a solid coupler, end to end against the beam coupler (needs gmsh).
add_test(NAME pipeline.fourbar_solid
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/fourbar_solid_test.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Solid elements against CalculiX on the same Gmsh meshes (needs ccx, gmsh, python3-h5py: scripts/install-deps).
add_test(NAME solid.calculix_reference
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/solid/ccx_compare_test.py ${CMAKE_BINARY_DIR}/bin
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(solid.calculix_reference PROPERTIES TIMEOUT 300)

# The fuzz triage's classification of fixed reports (a sanitizer false positive is not a finding,
# a leak through our code is).
add_test(NAME fuzz.triage COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/triage_test.py ${PROJECT_SOURCE_DIR}/)

# recover on trajectories written by an independent script (not flexstress-sim), CSV and HDF5,
# with and without the derivatives ad, add (needs python3-h5py: scripts/install-deps).
add_test(NAME recover.external_trajectory
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recover/external_trajectory_test.py ${CMAKE_BINARY_DIR}/bin
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(recover.external_trajectory PROPERTIES TIMEOUT 300)

# The history plot (scripts/plot_stress.py) on a stress file written by flexstress-recover.
add_test(NAME recover.plot_stress
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recover/plot_stress_test.py ${CMAKE_BINARY_DIR}/bin
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# recover's hot spots, fatigue damage (against an independent rainflow count), diagnostics and
# refusals, end to end on the beam example.
add_test(NAME recover.outputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recover/recover_outputs_test.py ${CMAKE_BINARY_DIR}/bin
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Design sweeps (docs/sweeps.md): stage invalidation, resume after SIGKILL, failed variants, and a
# single-node Slurm cluster against make -j (skipped with a message without the Slurm packages).
add_test(NAME sweep.make_and_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.make_and_slurm PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME sweep.slurm_local COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm_local_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.slurm_local PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The spatial showcase (pipelines/spatial, issue 13).
add_subdirectory(spatial)
