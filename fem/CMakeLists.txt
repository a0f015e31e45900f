# fem: the finite-element core below the stages: body models (mesh, material and section tables,
# supports, interfaces), mesh files (Gmsh, Abaqus), the element library (frames, the co-rotational
# beam, solids), assembly, couplings, CHOLMOD, modes (dense or Spectra) and static solves. fea builds modes and influence files on it, sim its nodal-beam bodies, recover
# the nodal-beam resultants.
add_library(flexstress_fem
  assembly.cpp body_model.cpp cholmod_solver.cpp corotational_beam.cpp corotational_beam_3d.cpp dof_map.cpp element_kind.cpp frame_element.cpp
  mesh_abaqus.cpp mesh_file.cpp mesh_gmsh.cpp modal_analysis.cpp solid_element.cpp solid_mesh.cpp solid_shape.cpp solid_stress.cpp
  static_solver.cpp static_supports.cpp surface_loads.cpp)
add_library(flexstress::fem ALIAS flexstress_fem)
target_link_libraries(flexstress_fem PUBLIC flexstress::common Eigen3::Eigen PRIVATE SuiteSparse::CHOLMOD Spectra::Spectra
                      OpenMP::OpenMP_CXX)
# OpenMP runs the element loops on all cores (element_batches.h); Eigen's own products stay
# serial, as they were.
target_compile_definitions(flexstress_fem PRIVATE EIGEN_DONT_PARALLELIZE)
