# sim: the multibody simulator, in rooms: model/ (the immutable scene model), scene/ (reading
# scenes), dynamics/ (body kinds, constraints, the DAE), assembly/ (initial conditions), run/
# (the IDA time loop and the command).
add_library(flexstress_sim
  model/driver_motion.cpp model/inertia_invariants.cpp model/load_history.cpp model/scene_model.cpp
  scene/body_reader.cpp scene/formulation.cpp scene/joint_reader.cpp scene/nodal_beam_reader.cpp
  scene/scene_reader.cpp scene/toml_readers.cpp
  dynamics/body.cpp dynamics/floating_body.cpp dynamics/joint_constraints.cpp dynamics/multibody_system.cpp
  dynamics/nodal_beam_body.cpp
  dynamics/spatial_nodal_beam_body.cpp
  dynamics/nodal_beam_shared.cpp
  assembly/initial_assembly.cpp assembly/static_preload.cpp
  run/equilibrated_dense_solver.cpp run/equilibrated_klu_solver.cpp run/generalized_alpha.cpp run/ida_integrator.cpp run/output_march.cpp run/sim_run.cpp run/simulation.cpp)
add_library(flexstress::sim ALIAS flexstress_sim)
target_link_libraries(flexstress_sim PUBLIC flexstress::common flexstress::fem Eigen3::Eigen
                      PRIVATE SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
                              SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::KLU)

add_executable(flexstress-sim main.cpp)
target_link_libraries(flexstress-sim PRIVATE flexstress::sim CLI11::CLI11)
