// Plain value types shared by plants, controllers and the simulator.
#pragma once

#include <Eigen/Core>

namespace elbench {

/// Joint-space vector, sized at run time (rad, rad/s, N·m, … as the name says).
using Vector = Eigen::VectorXd;
/// Joint-space matrix, sized at run time.
using Matrix = Eigen::MatrixXd;

/// A read-only view of a contiguous joint-space vector: binds to a Vector, a
/// fixed-size Vec<N>, a Map or a segment, never copies. Unlike
/// Eigen::Ref<const VectorXd>, which carries a hidden VectorXd for the copy
/// case (built and freed on every call, measured at ~2 ns a view in the
/// control-law benchmarks), it holds a pointer and a size only; an
/// expression without storage (a − b) must be evaluated first.
class ConstVecRef : public Eigen::Map<const Eigen::VectorXd> {
 public:
  template <class Derived>
  ConstVecRef(const Eigen::DenseBase<Derived>& v)  // NOLINT: implicit, like Eigen::Ref
      : Eigen::Map<const Eigen::VectorXd>(v.derived().data(), v.size()) {
    static_assert(Derived::InnerStrideAtCompileTime == 1, "ConstVecRef views contiguous vectors only");
    static_assert(Derived::IsVectorAtCompileTime, "ConstVecRef views vectors only");
  }
};
/// A writable view of a contiguous joint-space vector of the right size:
/// a pointer and a size, like ConstVecRef (Eigen::Ref's binding checks
/// cost more than a small law's arithmetic when built at every call).
class VecRef : public Eigen::Map<Eigen::VectorXd> {
 public:
  template <class Derived>
  VecRef(Eigen::DenseBase<Derived>& v)  // NOLINT: implicit, like Eigen::Ref
      : Eigen::Map<Eigen::VectorXd>(v.derived().data(), v.size()) {
    static_assert(Derived::InnerStrideAtCompileTime == 1, "VecRef views contiguous vectors only");
    static_assert(Derived::IsVectorAtCompileTime, "VecRef views vectors only");
  }
  /// A segment of a vector (`v.head(n)`), itself a view.
  template <class Xpr, int Rows, bool InnerPanel>
  VecRef(Eigen::Block<Xpr, Rows, 1, InnerPanel>&& segment)  // NOLINT: implicit
      : Eigen::Map<Eigen::VectorXd>(segment.data(), segment.size()) {
    static_assert(Eigen::Block<Xpr, Rows, 1, InnerPanel>::InnerStrideAtCompileTime == 1,
                  "VecRef views contiguous vectors only");
  }
  VecRef(const VecRef&) = default;
  using Eigen::Map<Eigen::VectorXd>::operator=;
  VecRef& operator=(const VecRef& other) {  // copies values, as Eigen::Ref does
    Eigen::Map<Eigen::VectorXd>::operator=(other);
    return *this;
  }
};
/// A writable view of a joint-space matrix of the right size.
using MatRef = Eigen::Ref<Eigen::MatrixXd>;

/// Fixed-size vector of N entries, the fast path inside plants, laws and the
/// simulator for small joint counts (N = Eigen::Dynamic: any count).
template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

/// Fixed-size N×N matrix.
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

/// The most joints a plant or a law may have: the bound that lets the
/// scratch of a run-time-sized evaluation live on the stack.
inline constexpr int kMaxJoints = 32;

/// A law's or a plant's working vector of N entries: fixed-size for a fixed
/// N; for N = Eigen::Dynamic sized at run time inside room for kMaxJoints
/// on the stack, so an evaluation at any joint count never allocates.
template <int N>
using LocalVec = Eigen::Matrix<double, N, 1, 0, N == Eigen::Dynamic ? kMaxJoints : N, 1>;
/// The same for an N×N matrix.
template <int N>
using LocalMat = Eigen::Matrix<double, N, N, 0, N == Eigen::Dynamic ? kMaxJoints : N, N == Eigen::Dynamic ? kMaxJoints : N>;

/// Measured joint state: angles q (rad) and velocities qd (rad/s), dim n each.
struct JointState {
  Vector q;
  Vector qd;
};

}  // namespace elbench
