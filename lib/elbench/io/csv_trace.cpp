#include "elbench/io/csv_trace.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace elbench::io {
namespace {
constexpr double kDeg = 180.0 / M_PI;
}

CsvTrace::CsvTrace(const std::string& path, int adaptive_size) : out_(path), path_(path), nz_(adaptive_size) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_ << "t,q1,q2,qd1,qd2,e1,e2,ed1,ed2,b1,b2,tau1,tau2";
  for (int j = 0; j < nz_; ++j) out_ << ",khat" << j;
  out_ << '\n';
}

void CsvTrace::put(double v) {
  if (used_) line_[used_++] = ',';
  // Shortest round-trip form at 9 significant digits: fast, and enough for plots.
  used_ = static_cast<std::size_t>(
      std::to_chars(line_ + used_, line_ + sizeof line_ - 2, v, std::chars_format::general, 9).ptr - line_);
}

void CsvTrace::on_sample(const sim::Sample<2>& s) {
  used_ = 0;
  put(s.t);
  for (int i = 0; i < 2; ++i) put(s.x.q[i] * kDeg);
  for (int i = 0; i < 2; ++i) put(s.ref.q[i] * kDeg);
  for (int i = 0; i < 2; ++i) put((s.x.q[i] - s.ref.q[i]) * kDeg);
  for (int i = 0; i < 2; ++i) put((s.x.qd[i] - s.ref.qd[i]) * kDeg);
  for (int i = 0; i < 2; ++i) put(s.bound.b[i] * kDeg);
  for (int i = 0; i < 2; ++i) put(s.tau[i]);
  for (int j = 0; j < nz_; ++j) put(s.z[j]);
  line_[used_++] = '\n';
  out_.write(line_, static_cast<std::streamsize>(used_));
}

void CsvTrace::close() {
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_ + " failed");
  out_.close();
}

}  // namespace elbench::io
