# sim: multibody simulation (IDA) producing trajectory files.
add_library(flexstress_sim fixed_body_simulation.cpp ida_integrator.cpp load_history.cpp scene.cpp sim_run.cpp
            driver_motion.cpp floating_body.cpp inertia_invariants.cpp joint_constraints.cpp multibody_scene.cpp
            multibody_simulation.cpp multibody_system.cpp nodal_beam.cpp nodal_beam_scene.cpp output_march.cpp
            scene_parsing.cpp)
add_library(flexstress::sim ALIAS flexstress_sim)
target_link_libraries(flexstress_sim PUBLIC flexstress::common flexstress::fea Eigen3::Eigen
                      PRIVATE SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

add_executable(flexstress-sim main.cpp)
target_link_libraries(flexstress-sim PRIVATE flexstress::sim CLI11::CLI11)
