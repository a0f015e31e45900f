// XDMF + HDF5 field output.
#include "common/field_file.h"

#include <cstdio>
#include <fstream>

#include "common/error.h"
#include "common/format.h"

namespace flexstress {
namespace {

// XDMF topology type numbers (Xdmf's XdmfTopologyType; the node orders of Abaqus and VTK agree
// for these elements).
int XdmfType(const std::string& type) {
  if (type == "tet4") return 6;
  if (type == "tet10") return 38;
  if (type == "hex8") return 9;
  if (type == "hex20" || type == "hex20r") return 48;
  throw InputError("field output: element type '" + type + "' has no XDMF topology");
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string FieldFileWriter::DataPathFor(const std::string& xdmf_path) {
  return xdmf_path.substr(0, xdmf_path.size() - 5) + ".h5";
}

FieldFileWriter::FieldFileWriter(const std::string& xdmf_path, const Eigen::VectorXd& frame_times_s,
                                 const std::string& quantity)
    : xdmf_path_(xdmf_path), quantity_(quantity), times_s_(frame_times_s) {
  if (!EndsWith(xdmf_path, ".xdmf")) throw InputError("--field " + xdmf_path + ": the field output must end in .xdmf");
  h5_path_ = DataPathFor(xdmf_path);
  h5_out_ = std::make_unique<AtomicOutput>(h5_path_);
  xdmf_out_ = std::make_unique<AtomicOutput>(xdmf_path_);
  h5_ = std::make_unique<H5Writer>(h5_out_->temp_path());
  h5_->Vector("/time_s", times_s_, "s");
}

FieldFileWriter::~FieldFileWriter() = default;

void FieldFileWriter::AddBody(const std::string& body, const SolidMeshTable& mesh) {
  Body b;
  b.n_nodes = static_cast<long>(mesh.node_ids.size());
  b.n_elements = mesh.n_elements();
  std::vector<std::int64_t> topology;
  for (int e = 0; e < mesh.n_elements(); ++e) {
    topology.push_back(XdmfType(mesh.element_types[static_cast<size_t>(e)]));
    for (int n : mesh.NodesOf(e)) topology.push_back(n);
  }
  b.topology_size = static_cast<long>(topology.size());
  const std::string g = "/" + body;
  h5_->Group(g);
  h5_->Matrix(g + "/xyz_m", mesh.node_xyz_m, "m");
  h5_->Ints(g + "/topology", topology);
  h5_->Ints(g + "/node_ids", mesh.node_ids);
  h5_->CreateFloatRows(g + "/" + quantity_ + "_Pa", times_s_.size(), b.n_nodes, "Pa");
  bodies_[body] = b;
  order_.push_back(body);
}

void FieldFileWriter::WriteFrame(const std::string& body, long frame, const Eigen::VectorXd& node_values_Pa) {
  h5_->WriteFloatRow("/" + body + "/" + quantity_ + "_Pa", frame, node_values_Pa);
}

void FieldFileWriter::Commit() {
  h5_->Close();
  const std::string data = BaseName(h5_path_);
  {
    std::ofstream x(xdmf_out_->temp_path());
    if (!x) throw InputError(xdmf_path_ + ": cannot write");
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"flexstress\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (long f = 0; f < times_s_.size(); ++f) {
      x << "   <Grid Name=\"frame " << f << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << FormatNumber(times_s_[f], "%.10g") << "\"/>\n";
      for (const auto& name : order_) {
        const Body& b = bodies_.at(name);
        x << "    <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
          << "     <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << b.n_elements << "\">\n"
          << "      <DataItem Dimensions=\"" << b.topology_size << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
          << data << ":/" << name << "/topology</DataItem>\n     </Topology>\n"
          << "     <Geometry GeometryType=\"XYZ\">\n      <DataItem Dimensions=\"" << b.n_nodes
          << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << data << ":/" << name << "/xyz_m</DataItem>\n"
          << "     </Geometry>\n"
          << "     <Attribute Name=\"" << quantity_ << "_Pa\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << "      <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << b.n_nodes << "\" Type=\"HyperSlab\">\n"
          << "       <DataItem Dimensions=\"3 2\" Format=\"XML\">" << f << " 0 1 1 1 " << b.n_nodes << "</DataItem>\n"
          << "       <DataItem Dimensions=\"" << times_s_.size() << " " << b.n_nodes
          << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << data << ":/" << name << "/" << quantity_
          << "_Pa</DataItem>\n      </DataItem>\n     </Attribute>\n    </Grid>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    x.close();
    if (!x) throw InputError(xdmf_path_ + ": write failed");
  }
  h5_out_->Commit();
  xdmf_out_->Commit();
}

}  // namespace flexstress
