#pragma once
// Problem, options and solution types of the dense QP solver (dual_active_set.hpp).
//
//   minimise    1/2 x'Hx + g'x
//   subject to  A_eq x = b_eq
//               c_lower <= C x <= c_upper      (either side may be infinite)
//               x_lower <=  x  <= x_upper      (either side may be infinite)
//
// All storage is sized by a Capacity: fixed (Eigen fixed-size matrices, no heap
// ever: the joint and central controllers) or runtime (Eigen::Dynamic, sized
// once at construction: tools and tests). The dimensions a problem actually
// uses (num_vars, num_eq, num_ineq) may be anything up to the capacity, so the
// controller can change its contact set without a new type. The solver code
// works on top-left blocks of this storage and is the same for both.
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace wbc::qp {

namespace internal {
/// A fixed-size matrix too large for Eigen's in-object limit
/// (EIGEN_STACK_ALLOCATION_LIMIT, 128 KiB: e.g. 150 x 110 doubles): the same
/// inline storage, seen through an Eigen::Map, so it still never touches the
/// heap and reads like a matrix.
template <typename Scalar, int kRows, int kCols>
class LargeFixedMatrix : public Eigen::Map<Eigen::Matrix<Scalar, kRows, kCols>> {
  using Base = Eigen::Map<Eigen::Matrix<Scalar, kRows, kCols>>;

 public:
  LargeFixedMatrix() : Base(storage_) {}
  LargeFixedMatrix(const LargeFixedMatrix& other) : Base(storage_) {
    std::copy(other.storage_, other.storage_ + kRows * kCols, storage_);
  }
  LargeFixedMatrix& operator=(const LargeFixedMatrix& other) {
    std::copy(other.storage_, other.storage_ + kRows * kCols, storage_);
    return *this;
  }
  using Base::operator=;

 private:
  alignas(16) Scalar storage_[kRows * kCols];
};

template <typename Scalar, int kRows, int kCols>
using StorageMatrix = std::conditional_t<
    (kRows != Eigen::Dynamic && kCols != Eigen::Dynamic &&
     static_cast<std::size_t>(kRows) * static_cast<std::size_t>(kCols) * sizeof(Scalar) >
         static_cast<std::size_t>(EIGEN_STACK_ALLOCATION_LIMIT)),
    LargeFixedMatrix<Scalar, kRows, kCols>, Eigen::Matrix<Scalar, kRows, kCols>>;
}  // namespace internal

/// Sizes of a problem's storage. kMaxVars etc. are either positive
/// compile-time maxima or Eigen::Dynamic (capacity chosen at construction).
template <typename ScalarT, int kMaxVarsT, int kMaxEqT, int kMaxIneqT>
struct Capacity {
  using Scalar = ScalarT;
  static constexpr int kMaxVars = kMaxVarsT;
  static constexpr int kMaxEq = kMaxEqT;
  static constexpr int kMaxIneq = kMaxIneqT;
  static constexpr bool kFixed =
      kMaxVars != Eigen::Dynamic && kMaxEq != Eigen::Dynamic && kMaxIneq != Eigen::Dynamic;
  static_assert(kFixed || (kMaxVars == Eigen::Dynamic && kMaxEq == Eigen::Dynamic &&
                           kMaxIneq == Eigen::Dynamic),
                "a capacity is either all fixed or all runtime");

  using MatrixNN = internal::StorageMatrix<Scalar, kMaxVars, kMaxVars>;
  using MatrixEN = internal::StorageMatrix<Scalar, kMaxEq, kMaxVars>;
  using MatrixIN = internal::StorageMatrix<Scalar, kMaxIneq, kMaxVars>;
  using VectorN = Eigen::Matrix<Scalar, kMaxVars, 1>;
  using VectorE = Eigen::Matrix<Scalar, kMaxEq, 1>;
  using VectorI = Eigen::Matrix<Scalar, kMaxIneq, 1>;
  using IndexN = Eigen::Matrix<int, kMaxVars, 1>;
};

template <typename Scalar>
using DynamicCapacity = Capacity<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>;

namespace internal {
/// Zero-fills a storage matrix; a runtime one is sized to rows x cols first
/// (the only allocation a runtime-capacity object ever makes).
template <typename Storage>
void InitStorage(Storage& m, Eigen::Index rows, Eigen::Index cols) {
  if constexpr (Storage::SizeAtCompileTime == Eigen::Dynamic) {
    m.setZero(rows, cols);
  } else {
    (void)rows;
    (void)cols;
    m.setZero();
  }
}
}  // namespace internal

/// How the cost's curvature is given.
enum class CostForm {
  kHessian,  ///< H (symmetric; only the lower triangle is read)
  kFactor,   ///< R upper triangular with H = R'R and g = -R' factor_rhs, i.e. the cost is
             ///< 1/2 |R x - factor_rhs|^2 + const (see least_squares_cost.hpp)
};

template <class Cap>
struct Problem {
  using Scalar = typename Cap::Scalar;

  /// Fixed capacity: storage is inline, nothing to size.
  Problem() requires(Cap::kFixed) { Init(Cap::kMaxVars, Cap::kMaxEq, Cap::kMaxIneq); }
  /// Runtime capacity: allocates once, here.
  Problem(int max_vars, int max_eq, int max_ineq) requires(!Cap::kFixed) {
    Init(max_vars, max_eq, max_ineq);
  }

  int MaxVars() const { return static_cast<int>(g.size()); }
  int MaxEq() const { return static_cast<int>(b_eq.size()); }
  int MaxIneq() const { return static_cast<int>(c_lower.size()); }

  /// Sets the used dimensions and resets every entry to an unconstrained,
  /// zero-cost problem (bounds infinite).
  void Reset(int vars, int eq, int ineq) {
    num_vars = vars;
    num_eq = eq;
    num_ineq = ineq;
    H.setZero();
    R.setZero();
    factor_rhs.setZero();
    g.setZero();
    A_eq.setZero();
    b_eq.setZero();
    C.setZero();
    c_lower.setConstant(-kInfinity);
    c_upper.setConstant(kInfinity);
    x_lower.setConstant(-kInfinity);
    x_upper.setConstant(kInfinity);
    cost_form = CostForm::kHessian;
  }

  /// Reset for a caller that rebuilds its problem every tick: zeroes only the
  /// first eq_rows rows of A_eq and ineq_rows rows of C, the rows it has
  /// written since the last Reset (the rows beyond them must still be zero),
  /// and leaves H and R alone: the cost starts with BeginLeastSquaresCost.
  /// Reset rewrites all of the storage (~350 KB for a whole-body QP) instead.
  void ResetWrittenRows(int vars, int eq_rows, int ineq_rows) {
    num_vars = vars;
    num_eq = 0;
    num_ineq = 0;
    factor_rhs.setZero();
    g.setZero();
    A_eq.topRows(eq_rows).setZero();
    b_eq.setZero();
    C.topRows(ineq_rows).setZero();
    c_lower.setConstant(-kInfinity);
    c_upper.setConstant(kInfinity);
    x_lower.setConstant(-kInfinity);
    x_upper.setConstant(kInfinity);
  }

  static constexpr Scalar kInfinity = std::numeric_limits<Scalar>::infinity();

  int num_vars = 0;
  int num_eq = 0;
  int num_ineq = 0;
  CostForm cost_form = CostForm::kHessian;
  typename Cap::MatrixNN H;  ///< read when cost_form == kHessian (lower triangle)
  typename Cap::MatrixNN R;  ///< read when cost_form == kFactor (upper triangle)
  /// kFactor only: the solver takes J'g from it (-factor_rhs), which keeps
  /// the digits of tiny-weight tasks that summing g = -R' factor_rhs loses.
  /// g must still hold -R' factor_rhs (objective and KKT check use it).
  typename Cap::VectorN factor_rhs;
  typename Cap::VectorN g;
  typename Cap::MatrixEN A_eq;
  typename Cap::VectorE b_eq;
  typename Cap::MatrixIN C;
  typename Cap::VectorI c_lower;
  typename Cap::VectorI c_upper;
  typename Cap::VectorN x_lower;
  typename Cap::VectorN x_upper;

 private:
  void Init(int max_vars, int max_eq, int max_ineq) {
    internal::InitStorage(H, max_vars, max_vars);
    internal::InitStorage(R, max_vars, max_vars);
    internal::InitStorage(factor_rhs, max_vars, 1);
    internal::InitStorage(g, max_vars, 1);
    internal::InitStorage(A_eq, max_eq, max_vars);
    internal::InitStorage(b_eq, max_eq, 1);
    internal::InitStorage(C, max_ineq, max_vars);
    internal::InitStorage(c_lower, max_ineq, 1);
    internal::InitStorage(c_upper, max_ineq, 1);
    internal::InitStorage(x_lower, max_vars, 1);
    internal::InitStorage(x_upper, max_vars, 1);
    Reset(0, 0, 0);
  }
};

enum class Status {
  kOptimal,
  kInfeasible,          ///< certified: a violated constraint is a nonpositive combination of active ones
  kIterationLimit,
  kNotStrictlyConvex,   ///< H (or R) singular and proximal regularisation disabled
  kNumericalFailure,    ///< the result failed its own KKT check, or arithmetic broke down
  kInvalidInput,        ///< dimensions beyond capacity, NaN in the data, lower > upper
};

constexpr const char* ToString(Status status) {
  switch (status) {
    case Status::kOptimal: return "optimal";
    case Status::kInfeasible: return "infeasible";
    case Status::kIterationLimit: return "iteration_limit";
    case Status::kNotStrictlyConvex: return "not_strictly_convex";
    case Status::kNumericalFailure: return "numerical_failure";
    case Status::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

/// What to do when H is singular (to the tolerance below).
enum class SemidefiniteHandling {
  kProximal,  ///< solve a sequence of QPs with H + rho I, each warm-started (proximal point)
  kReport,    ///< return Status::kNotStrictlyConvex
};

template <typename Scalar>
struct Options {
  /// Add or drop steps of the main loop before kIterationLimit; 0 picks
  /// 3 (n + n_eq + 2 n_ineq + 2 n) + 50.
  int max_iterations = 0;
  /// Start from the active set the workspace kept from its previous solve.
  bool warm_start = true;
  SemidefiniteHandling semidefinite = SemidefiniteHandling::kProximal;
  /// A constraint counts as violated when its distance (in x, row normalised)
  /// exceeds this times max(1, |b|/|n|).
  Scalar feasibility_tolerance = std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10)
                                     ? Scalar(2e-5) : Scalar(1e-9);
  /// A new constraint is linearly dependent on the active ones when the part
  /// of J'n outside the active range is below this fraction of |J'n|.
  Scalar dependency_tolerance = std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10)
                                    ? Scalar(1e-5) : Scalar(1e-11);
  /// H counts as singular when a pivot of its Cholesky factor, squared, is
  /// below this fraction of the largest diagonal entry of H.
  Scalar singular_tolerance = std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10)
                                  ? Scalar(1e-6) : Scalar(1e-13);
  /// Proximal weight rho, relative to max(1, max_i H_ii).
  Scalar proximal_weight = std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10)
                               ? Scalar(1e-3) : Scalar(1e-7);
  /// Proximal iterations stop when the step max|x_k+1 - x_k| falls below
  /// this times (1 + max|x|).
  Scalar proximal_step_tolerance = std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10)
                                       ? Scalar(1e-6) : Scalar(1e-12);
  int max_proximal_iterations = 200;
  /// The returned point must pass its own KKT check (kkt_residuals.hpp) to
  /// this relative tolerance, or the status is kNumericalFailure.
  Scalar kkt_tolerance = std::numeric_limits<Scalar>::epsilon() > Scalar(1e-10)
                             ? Scalar(1e-3) : Scalar(1e-7);
  /// |values| at or above this are infinite (MPS files use 1e20 or 1e30).
  Scalar infinity = Scalar(1e20);
};

/// The solution and its multipliers, in the sign convention
///   H x + g = A_eq' y_eq + C' z_ineq + z_bounds,
/// z_ineq(i) >= 0 when row i sits at its lower side, <= 0 at its upper side
/// (the same for z_bounds). On any status but kOptimal, x is the last finite
/// iterate (zero if none) and the multipliers are zero; never NaN.
template <class Cap>
struct Solution {
  using Scalar = typename Cap::Scalar;

  Solution() requires(Cap::kFixed) { Init(Cap::kMaxVars, Cap::kMaxEq, Cap::kMaxIneq); }
  Solution(int max_vars, int max_eq, int max_ineq) requires(!Cap::kFixed) {
    Init(max_vars, max_eq, max_ineq);
  }

  Status status = Status::kInvalidInput;
  Scalar objective = 0;      ///< 1/2 x'Hx + g'x (no constant)
  int iterations = 0;        ///< add and drop steps of the main loop, over all proximal rounds
  int warm_start_additions = 0;  ///< constraints re-added from the previous active set
  int proximal_iterations = 0;   ///< 0 when H was positive definite
  int num_active = 0;            ///< equalities plus active inequality sides
  typename Cap::VectorN x;
  typename Cap::VectorE y_eq;
  typename Cap::VectorI z_ineq;
  typename Cap::VectorN z_bounds;

 private:
  void Init(int max_vars, int max_eq, int max_ineq) {
    internal::InitStorage(x, max_vars, 1);
    internal::InitStorage(y_eq, max_eq, 1);
    internal::InitStorage(z_ineq, max_ineq, 1);
    internal::InitStorage(z_bounds, max_vars, 1);
  }
};

}  // namespace wbc::qp
