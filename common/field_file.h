// The field output: an XDMF 3 file and its HDF5 data, which ParaView opens to animate a stress
// measure on the meshes of solid bodies (docs/file-formats.md §7). The HDF5 file holds, per
// body, the mesh (node coordinates in the body frame, mixed topology) and one single-precision
// row per frame; frames are written as recover computes them, so no series is held whole.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/atomic_output.h"
#include "common/h5_file.h"
#include "common/solid_mesh_table.h"

namespace flexstress {

class FieldFileWriter {
 public:
  /// `xdmf_path` must end in ".xdmf"; the data go to the same path ending in ".h5".
  /// @throws InputError for another ending.
  FieldFileWriter(const std::string& xdmf_path, const Eigen::VectorXd& frame_times_s, const std::string& quantity);
  ~FieldFileWriter();

  /// Adds a body's mesh and its (frames x nodes) series.
  void AddBody(const std::string& body, const SolidMeshTable& mesh);
  /// Writes frame `frame` (0-based) of `body`: the quantity at every node (Pa).
  void WriteFrame(const std::string& body, long frame, const Eigen::VectorXd& node_values_Pa);
  /// Closes the HDF5 file, writes the XDMF file and renames both into place (data first: the
  /// XDMF file, which names the data, appears last).
  void Commit();

  const std::string& h5_path() const { return h5_path_; }
  static std::string DataPathFor(const std::string& xdmf_path);

 private:
  struct Body {
    long n_nodes = 0, n_elements = 0, topology_size = 0;
  };
  std::string xdmf_path_, h5_path_, quantity_;
  Eigen::VectorXd times_s_;
  std::unique_ptr<AtomicOutput> h5_out_, xdmf_out_;
  std::unique_ptr<H5Writer> h5_;
  std::vector<std::string> order_;
  std::map<std::string, Body> bodies_;
};

}  // namespace flexstress
