// Thin RAII layer over the HDF5 C API for the flexstress file schema: matrices stored row-major
// with their natural (rows x cols) shape, string/number attributes, and readers that check shapes
// and name the file and dataset in every error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexstress {

/// Writes one HDF5 file (the caller passes the temporary path of an AtomicOutput).
class H5Writer {
 public:
  explicit H5Writer(const std::string& path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  /// Creates group `path` (parents must exist).
  void Group(const std::string& path);
  enum class Compression { kDeflate, kNone };
  /// (rows x cols) dataset with a `unit` attribute (empty: none). kDeflate: chunked and compressed
  /// when large (time series); kNone: contiguous (dense coefficient matrices).
  void Matrix(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& unit,
              Compression compression = Compression::kDeflate);
  void Vector(const std::string& path, const Eigen::Ref<const Eigen::VectorXd>& v, const std::string& unit);
  void Ints(const std::string& path, const std::vector<std::int64_t>& v);
  void Strings(const std::string& path, const std::vector<std::string>& v);
  void Attr(const std::string& object, const std::string& name, const std::string& value);
  void Attr(const std::string& object, const std::string& name, double value);
  void AttrInt(const std::string& object, const std::string& name, std::int64_t value);
  /// A (rows x cols) single-precision dataset written one row at a time (field series, streamed
  /// as they are computed: nothing holds the whole series).
  void CreateFloatRows(const std::string& path, long rows, long cols, const std::string& unit);
  void WriteFloatRow(const std::string& path, long row, const Eigen::Ref<const Eigen::VectorXd>& values);
  /// Flushes and closes; errors surface here rather than in the destructor.
  void Close();

 private:
  std::string path_;
  std::int64_t file_ = -1;
};

/// Reads one HDF5 file; every error is an InputError naming the file and the object.
class H5Reader {
 public:
  explicit H5Reader(const std::string& path);
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool Exists(const std::string& path) const;
  /// Dataset as a matrix; `rows`/`cols` < 0 accept any size. Rejects NaN/Inf.
  Eigen::MatrixXd Matrix(const std::string& path, long rows = -1, long cols = -1) const;
  Eigen::VectorXd Vector(const std::string& path, long size = -1) const;
  std::vector<std::int64_t> Ints(const std::string& path, long size = -1) const;
  std::vector<std::string> Strings(const std::string& path) const;
  /// Names of the members of a group, in name order.
  std::vector<std::string> Members(const std::string& group) const;
  bool HasAttr(const std::string& object, const std::string& name) const;
  std::string AttrString(const std::string& object, const std::string& name) const;
  double AttrDouble(const std::string& object, const std::string& name) const;
  std::int64_t AttrInt(const std::string& object, const std::string& name) const;

  /// Checks the root attributes `schema` and `schema_version` (between `oldest` and `version`;
  /// oldest < 0: exactly `version`), and returns the version.
  std::int64_t RequireSchema(const std::string& schema, std::int64_t version, std::int64_t oldest = -1) const;

  const std::string& path() const { return path_; }
  [[noreturn]] void Fail(const std::string& object, const std::string& message) const;

 private:
  std::string path_;
  std::int64_t file_ = -1;
};

}  // namespace flexstress
