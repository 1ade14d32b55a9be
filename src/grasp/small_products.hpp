// C += α·A·B on small column-major blocks as plain loops the compiler vectorises: at a hand's
// sizes (a few to a few dozen rows) Eigen's product dispatch costs more than the arithmetic.
#pragma once

#include <Eigen/Core>

namespace bioaware::grasp::detail {

// c[i] += Σ_p a_p[i]·b_p over one column. The pointers are restrict-qualified parameters so
// the compiler vectorises without run-time alias checks, which would cost more than the
// work at these lengths (callers guarantee c overlaps no a_p).
inline void columnUpdate(Eigen::Index m, double* __restrict c, const double* __restrict a0, double b0) {
  for (Eigen::Index i = 0; i < m; ++i) c[i] += a0[i] * b0;
}
inline void columnUpdate(Eigen::Index m, double* __restrict c, const double* __restrict a0, const double* __restrict a1,
                         const double* __restrict a2, double b0, double b1, double b2) {
  for (Eigen::Index i = 0; i < m; ++i) c[i] += a0[i] * b0 + a1[i] * b1 + a2[i] * b2;
}
inline void columnUpdate(Eigen::Index m, double* __restrict c, const double* __restrict a0, const double* __restrict a1,
                         const double* __restrict a2, const double* __restrict a3, const double* __restrict a4,
                         const double* __restrict a5, const double* b, double alpha) {
  const double b0 = alpha * b[0], b1 = alpha * b[1], b2 = alpha * b[2], b3 = alpha * b[3], b4 = alpha * b[4], b5 = alpha * b[5];
  for (Eigen::Index i = 0; i < m; ++i) c[i] += a0[i] * b0 + a1[i] * b1 + a2[i] * b2 + a3[i] * b3 + a4[i] * b4 + a5[i] * b5;
}

/// addProduct for a fixed small block: M × K, all loops of known length (unrolled, no
/// remainder handling), alpha·(Σ_p a_p b_p) added to c as in the loops above.
template <int M, int K>
void fixedProduct(Eigen::Index n, double alpha, const double* __restrict a, Eigen::Index lda, const double* __restrict b,
                  Eigen::Index ldb, double* __restrict c, Eigen::Index ldc) {
  for (Eigen::Index j = 0; j < n; ++j) {
    double bj[K];
    for (int p = 0; p < K; ++p) bj[p] = alpha * b[j * ldb + p];
    double* cj = c + j * ldc;
    for (int i = 0; i < M; ++i) {
      double sum = a[i] * bj[0];
      for (int p = 1; p < K; ++p) sum += a[p * lda + i] * bj[p];
      cj[i] += sum;
    }
  }
}

/// fixedProduct<m, K> for m = 1 … 8 (a finger's joints, an object wrench); false otherwise.
template <int K>
bool smallFixedProduct(Eigen::Index m, Eigen::Index n, double alpha, const double* a, Eigen::Index lda, const double* b,
                       Eigen::Index ldb, double* c, Eigen::Index ldc) {
  switch (m) {
    case 1: fixedProduct<1, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 2: fixedProduct<2, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 3: fixedProduct<3, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 4: fixedProduct<4, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 5: fixedProduct<5, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 6: fixedProduct<6, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 7: fixedProduct<7, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    case 8: fixedProduct<8, K>(n, alpha, a, lda, b, ldb, c, ldc); return true;
    default: return false;
  }
}

/// c (m × n) += alpha · a (m × k) · b (k × n). Each argument is a column-major matrix, block or
/// map with unit inner stride; c must not overlap a or b. K = 6 fixes k at compile time (the
/// 6 columns of an object wrench): each column of c is then read and written once; K = 0
/// takes a's columns three at a time (a point contact's three rows in one pass). Blocks of
/// at most 8 rows with k = 3 or 6 go to fixedProduct.
template <int K = 0, class A, class B, class C>
void addProduct(double alpha, const A& a, const B& b, C&& c) {
  static_assert(!(A::Flags & Eigen::RowMajorBit) && !(B::Flags & Eigen::RowMajorBit), "column-major only");
  static_assert(K == 0 || K == 6, "K: 0 (run time) or 6");
  const Eigen::Index m = c.rows(), n = c.cols(), k = a.cols();
  eigen_assert(a.rows() == m && b.rows() == k && b.cols() == n && (K == 0 || k == K));
  eigen_assert(a.innerStride() == 1 && b.innerStride() == 1 && c.innerStride() == 1);
  const double* pa = a.data();
  const double* pb = b.data();
  double* pc = c.data();
  const Eigen::Index lda = a.outerStride(), ldb = b.outerStride(), ldc = c.outerStride();
  // Short columns with a point contact's 3 or a wrench's 6 rows of b: the fixed-size kernels.
  if (k == 3 && smallFixedProduct<3>(m, n, alpha, pa, lda, pb, ldb, pc, ldc)) return;
  if (k == 6 && smallFixedProduct<6>(m, n, alpha, pa, lda, pb, ldb, pc, ldc)) return;
  for (Eigen::Index j = 0; j < n; ++j) {
    double* cj = pc + j * ldc;
    const double* bj = pb + j * ldb;
    if constexpr (K == 6) {
      columnUpdate(m, cj, pa, pa + lda, pa + 2 * lda, pa + 3 * lda, pa + 4 * lda, pa + 5 * lda, bj, alpha);
    } else {
      Eigen::Index p = 0;
      for (; p + 2 < k; p += 3) {
        const double* a0 = pa + p * lda;
        columnUpdate(m, cj, a0, a0 + lda, a0 + 2 * lda, alpha * bj[p], alpha * bj[p + 1], alpha * bj[p + 2]);
      }
      for (; p < k; ++p) columnUpdate(m, cj, pa + p * lda, alpha * bj[p]);
    }
  }
}

}  // namespace bioaware::grasp::detail
