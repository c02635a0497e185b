#include "elbench/metrics/npy_trace.hpp"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "elbench/base/units.hpp"
#include "elbench/metrics/csv_trace.hpp"

namespace elbench::metrics {

std::string NpyTrace::header(const std::vector<std::string>& fields, std::size_t rows) {
  std::string dict = "{'descr': [";
  for (const auto& f : fields) dict += "('" + f + "', '<f8'), ";
  char shape[64];
  std::snprintf(shape, sizeof shape, "(%20zu,)", rows);  // fixed width: rewritten in place at the end
  dict += "], 'fortran_order': False, 'shape': " + std::string(shape) + ", }";
  // Magic (6) + version (2) + length (2) + dictionary + '\n', padded with
  // spaces to a multiple of 64 bytes, as the format asks.
  std::size_t total = 10 + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw std::runtime_error("a trace with too many columns for the .npy 1.0 header");
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  return out + dict;
}

NpyTrace::NpyTrace(const std::string& path, int n, int nz)
    : out_(path, std::ios::binary), path_(path), fields_(trace_columns(n, nz)), row_(fields_.size()) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_ << header(fields_, 0);
}

void NpyTrace::on_sample(const sim::Sample& s) {
  const Eigen::Index n = s.q.size();
  std::size_t k = 0;
  row_[k++] = s.t;
  for (Eigen::Index i = 0; i < n; ++i) row_[k++] = s.q[i] * kDegPerRad;
  for (Eigen::Index i = 0; i < n; ++i) row_[k++] = s.q_ref[i] * kDegPerRad;
  for (Eigen::Index i = 0; i < n; ++i) row_[k++] = (s.q[i] - s.q_ref[i]) * kDegPerRad;
  for (Eigen::Index i = 0; i < n; ++i) row_[k++] = (s.qd[i] - s.qd_ref[i]) * kDegPerRad;
  for (Eigen::Index i = 0; i < n; ++i) row_[k++] = s.b[i] * kDegPerRad;
  for (Eigen::Index i = 0; i < n; ++i) row_[k++] = s.tau[i];
  for (Eigen::Index j = 0; j < s.z.size(); ++j) row_[k++] = s.z[j];
  // x86-64 and aarch64 are little-endian, as '<f8' says.
  out_.write(reinterpret_cast<const char*>(row_.data()), static_cast<std::streamsize>(row_.size() * sizeof(double)));
  ++rows_;
}

void NpyTrace::close() {
  out_.seekp(0);
  out_ << header(fields_, rows_);
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_ + " failed");
  out_.close();
}

std::unique_ptr<TraceFile> make_trace(TraceFormat format, const std::string& path, int dofs, int adaptive_size) {
  const std::string file = path + extension(format);
  if (format == TraceFormat::npy) return std::make_unique<NpyTrace>(file, dofs, adaptive_size);
  return std::make_unique<CsvTrace>(file, dofs, adaptive_size);
}

}  // namespace elbench::metrics
