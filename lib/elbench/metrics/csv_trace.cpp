#include "elbench/metrics/csv_trace.hpp"

#include <charconv>
#include <stdexcept>

#include "elbench/base/units.hpp"

namespace elbench::metrics {
namespace {
constexpr std::size_t kMaxNumber = 32;  // chars of one number at 9 significant digits, with its comma
}

CsvTrace::CsvTrace(const std::string& path, int n, int nz)
    : out_(path), path_(path), line_(static_cast<std::size_t>(1 + 6 * n + nz) * kMaxNumber + 1) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  const auto columns = trace_columns(n, nz);
  for (std::size_t c = 0; c < columns.size(); ++c) out_ << (c ? "," : "") << columns[c];
  out_ << '\n';
}

std::vector<std::string> trace_columns(int n, int nz) {
  std::vector<std::string> out{"t"};
  for (const char* column : {"q", "q_ref", "e", "ed", "b", "tau"}) {
    for (int i = 1; i <= n; ++i) out.push_back(column + std::to_string(i));
  }
  for (int j = 0; j < nz; ++j) out.push_back("khat" + std::to_string(j));
  return out;
}

void CsvTrace::put(double v) {
  if (used_) line_[used_++] = ',';
  // Shortest round-trip form at 9 significant digits: fast, and enough for plots.
  char* begin = line_.data() + used_;
  used_ = static_cast<std::size_t>(
      std::to_chars(begin, begin + kMaxNumber - 1, v, std::chars_format::general, 9).ptr - line_.data());
}

void CsvTrace::on_sample(const sim::Sample& s) {
  used_ = 0;
  const Eigen::Index n = s.q.size();
  put(s.t);
  for (Eigen::Index i = 0; i < n; ++i) put(s.q[i] * kDegPerRad);
  for (Eigen::Index i = 0; i < n; ++i) put(s.q_ref[i] * kDegPerRad);
  for (Eigen::Index i = 0; i < n; ++i) put((s.q[i] - s.q_ref[i]) * kDegPerRad);
  for (Eigen::Index i = 0; i < n; ++i) put((s.qd[i] - s.qd_ref[i]) * kDegPerRad);
  for (Eigen::Index i = 0; i < n; ++i) put(s.b[i] * kDegPerRad);
  for (Eigen::Index i = 0; i < n; ++i) put(s.tau[i]);
  for (Eigen::Index j = 0; j < s.z.size(); ++j) put(s.z[j]);
  line_[used_++] = '\n';
  out_.write(line_.data(), static_cast<std::streamsize>(used_));
}

void CsvTrace::close() {
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_ + " failed");
  out_.close();
}

}  // namespace elbench::metrics
