#pragma once
// The exact solution of a linear system with an exponential input and a linearly varying matrix
// over one interval,
//
//   p z = (A + tau A') z + b e^{s tau},   z(0) = z0,   0 <= tau <= h,
//
// as its Taylor series z(tau) = sum_k c_k tau^k, whose coefficients follow from the equation:
//
//   c_0 = z0,   (k + 1) c_{k+1} = A c_k + A' c_{k-1} + b s^k / k!
//
// (s = 0: a constant input; A' = 0: a constant matrix, where the series is the matrix
// exponential's action e^{A tau} z0 + int_0^tau e^{A (tau - u)} b e^{s u} du). It is summed until
// its terms fall below the rounding of the state, so the result is exact to machine precision.
// The caller keeps ||A|| h <= kMaxNormStep (and |s| h, ||A'|| h^2 likewise), where it converges in
// about ten terms: no exponential is formed, so the cost does not depend on whether an interval
// length recurs.
#include <algorithm>
#include <cmath>
#include <complex>

namespace afo::plant {

using cplx = std::complex<double>;

// |re| + |im| >= |z|: the magnitude bound of the convergence tests (no square root).
inline double magnitude_bound(const cplx& z) { return std::fabs(z.real()) + std::fabs(z.imag()); }

template <int N>
struct LinearSystem {
  cplx a[N][N];       // A
  cplx a_rate[N][N];  // A' [1/s^2]; used only when varying
  bool varying = false;
  cplx b[N];          // input amplitude at tau = 0
  cplx s = 0.0;       // input exponent [1/s]: 0 constant, j omega a rotating supply
};

// Largest ||A||_inf h (row-sum norm) per series; longer intervals are split into pieces.
constexpr double kMaxNormStep = 0.5;

template <int N>
double row_sum_norm(const LinearSystem<N>& sys) {
  double norm = magnitude_bound(sys.s);
  for (int r = 0; r < N; ++r) {
    double row = 0.0;
    for (int c = 0; c < N; ++c) row += magnitude_bound(sys.a[r][c]);
    norm = std::max(norm, row);
  }
  return norm;
}

// a b without the C99 Annex G checks of std::complex's operator* (no infinities arise here).
inline cplx mul(const cplx& a, const cplx& b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// 1/k, k = 0..kMaxTerms (entry 0 unused).
constexpr int kMaxSeriesTerms = 40;
struct ReciprocalTable {
  double v[kMaxSeriesTerms + 1];
  constexpr ReciprocalTable() : v() {
    for (int k = 1; k <= kMaxSeriesTerms; ++k) v[k] = 1.0 / k;
  }
  constexpr double operator[](int k) const { return v[k]; }
};
inline constexpr ReciprocalTable kReciprocal{};

template <int N>
class TaylorSolution {
 public:
  static constexpr int kMaxTerms = kMaxSeriesTerms;

  // The coefficients up to the last one above the rounding of the state, and the solution's
  // values at h/2 and h, the integral of its first component over [0, h] and the input's
  // integral, summed in the same pass.
  void build(const LinearSystem<N>& sys, const cplx* z0, double h) {
    constexpr double kTolerance = 0x1p-53;  // the last term kept is below half an ulp of the state
    // Real arithmetic on locals: stores to the members could alias the system and would force
    // the compiler to reload it at every term; 1/k from a table (a division per term would be
    // the longest latency of the loop).
    double ar[N][N], ai[N][N], dr[N][N], di[N][N], cr[N], ci[N], pr[N], pi[N], er[N], ei[N], mr[N], mi[N];
    const bool varying = sys.varying;
    for (int r = 0; r < N; ++r)
      for (int q = 0; q < N; ++q) {
        ar[r][q] = sys.a[r][q].real();
        ai[r][q] = sys.a[r][q].imag();
        dr[r][q] = varying ? sys.a_rate[r][q].real() : 0.0;
        di[r][q] = varying ? sys.a_rate[r][q].imag() : 0.0;
      }
    double scale = 0.0, variation[N];
    for (int r = 0; r < N; ++r) {
      variation[r] = 0.0;
      c_[0][r] = z0[r];
      er[r] = mr[r] = cr[r] = z0[r].real();
      ei[r] = mi[r] = ci[r] = z0[r].imag();
      pr[r] = pi[r] = 0.0;  // c_{k-1}
      scale = std::max(scale, magnitude_bound(z0[r]));
    }
    double qr = h * cr[0], qi = h * ci[0];  // int_0^h z_0
    // The input's Taylor coefficients b s^k / k!: only the first with a constant input.
    const bool rotating = sys.s != 0.0;
    cplx u[N], input_integral[N];
    for (int r = 0; r < N; ++r) {
      u[r] = sys.b[r];
      input_integral[r] = h * sys.b[r];
    }
    double hk = h, mk = 0.5 * h;  // h^{k+1}, (h/2)^{k+1}
    int n = 1;
    for (int k = 0; k + 1 < kMaxTerms; ++k) {
      const double inv = kReciprocal[k + 1];
      double nr[N], ni[N], term = 0.0;
      for (int r = 0; r < N; ++r) {
        double xr = u[r].real(), xi = u[r].imag();
        for (int q = 0; q < N; ++q) {
          xr += ar[r][q] * cr[q] - ai[r][q] * ci[q];
          xi += ar[r][q] * ci[q] + ai[r][q] * cr[q];
        }
        if (varying)
          for (int q = 0; q < N; ++q) {
            xr += dr[r][q] * pr[q] - di[r][q] * pi[q];
            xi += dr[r][q] * pi[q] + di[r][q] * pr[q];
          }
        nr[r] = xr * inv;
        ni[r] = xi * inv;
        term = std::max(term, std::fabs(nr[r]) + std::fabs(ni[r]));
      }
      for (int r = 0; r < N; ++r) {
        pr[r] = cr[r];
        pi[r] = ci[r];
        cr[r] = nr[r];
        ci[r] = ni[r];
        c_[k + 1][r] = cplx(nr[r], ni[r]);
        er[r] += nr[r] * hk;
        ei[r] += ni[r] * hk;
        mr[r] += nr[r] * mk;
        mi[r] += ni[r] * mk;
        variation[r] += (std::fabs(nr[r]) + std::fabs(ni[r])) * hk;
      }
      const double w = hk * h * kReciprocal[k + 2];
      qr += nr[0] * w;
      qi += ni[0] * w;
      double input_term = 0.0;
      if (rotating) {
        for (int r = 0; r < N; ++r) {
          u[r] = mul(u[r], sys.s) * inv;                          // b s^{k+1} / (k+1)!
          input_integral[r] += u[r] * (hk * kReciprocal[k + 2]);  // int_0^h b s^{k+1} tau^{k+1} / (k+1)!
          input_term = std::max(input_term, magnitude_bound(u[r]));
        }
      } else if (k == 0) {
        for (int r = 0; r < N; ++r) u[r] = 0.0;
      }
      n = k + 2;
      term *= hk;
      if (k == 0) scale = std::max(scale, term);
      hk *= h;
      mk *= 0.5 * h;
      if (term <= kTolerance * scale && input_term * hk <= kTolerance * scale) break;
    }
    n_ = n;
    h_ = h;
    integral_ = cplx(qr, qi);
    for (int r = 0; r < N; ++r) {
      end_[r] = cplx(er[r], ei[r]);
      mid_[r] = cplx(mr[r], mi[r]);
      input_integral_[r] = input_integral[r];
      variation_[r] = variation[r];
    }
  }

  const cplx* end() const { return end_; }             // z(h)
  const cplx* mid() const { return mid_; }             // z(h/2)
  const cplx& integral() const { return integral_; }   // int_0^h z_0 dtau (the first component)
  const cplx* input_integral() const { return input_integral_; }  // int_0^h b e^{s tau} dtau
  // sum_k>=1 |c_k| h^k >= |z(tau) - z(0)| on [0, h], per component (|.| as magnitude_bound).
  const double* variation() const { return variation_; }
  int terms() const { return n_; }
  const cplx* coefficient(int k) const { return c_[k]; }
  double length() const { return h_; }

 private:
  int n_ = 1;
  double h_ = 0.0;
  cplx c_[kMaxTerms][N];
  cplx end_[N], mid_[N], input_integral_[N];
  cplx integral_;
  double variation_[N];
};

}  // namespace afo::plant
