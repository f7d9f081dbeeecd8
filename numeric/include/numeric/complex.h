#ifndef AFODRIVE_NUMERIC_COMPLEX_H
#define AFODRIVE_NUMERIC_COMPLEX_H
// Space vector x = re + j im over the scalar type T.
//
// The paper writes the machine in 2x2 blocks alpha*I + beta*J with J = [[0,-1],[1,0]] (its
// Appendix B); every such block is multiplication by the complex number alpha + j beta, so the
// observer is written here in complex form: a 4x4 real system becomes a 2x2 complex one.
#include "numeric/scalar.h"

namespace afo {
namespace num {

template <typename T>
struct Complex {
  T re;
  T im;
  Complex() : re(T(0.0f)), im(T(0.0f)) {}
  Complex(T r, T i) : re(r), im(i) {}
};

template <typename T>
inline Complex<T> operator+(const Complex<T>& a, const Complex<T>& b) {
  return Complex<T>(a.re + b.re, a.im + b.im);
}
template <typename T>
inline Complex<T> operator-(const Complex<T>& a, const Complex<T>& b) {
  return Complex<T>(a.re - b.re, a.im - b.im);
}
template <typename T>
inline Complex<T> operator-(const Complex<T>& a) {
  return Complex<T>(-a.re, -a.im);
}
template <typename T>
inline Complex<T> operator*(const Complex<T>& a, const Complex<T>& b) {
  return Complex<T>(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}
template <typename T>
inline Complex<T> operator*(T s, const Complex<T>& a) {
  return Complex<T>(s * a.re, s * a.im);
}
template <typename T>
inline Complex<T> operator*(const Complex<T>& a, T s) {
  return Complex<T>(s * a.re, s * a.im);
}
template <typename T>
inline Complex<T> conj(const Complex<T>& a) {
  return Complex<T>(a.re, -a.im);
}
// j * a (rotation by +90 degrees): the paper's J applied to a vector.
template <typename T>
inline Complex<T> mul_j(const Complex<T>& a) {
  return Complex<T>(-a.im, a.re);
}
template <typename T>
inline T norm2(const Complex<T>& a) {
  return a.re * a.re + a.im * a.im;
}
// Im(a * conj(b)) = a.im b.re - a.re b.im: the cross product used by the adaptation laws.
template <typename T>
inline T cross(const Complex<T>& a, const Complex<T>& b) {
  return a.im * b.re - a.re * b.im;
}
// Re(a * conj(b)) = a.re b.re + a.im b.im.
template <typename T>
inline T dot(const Complex<T>& a, const Complex<T>& b) {
  return a.re * b.re + a.im * b.im;
}

// Unit vector e^{j theta}.
template <typename T>
inline Complex<T> unit_vector(T theta) {
  Complex<T> u;
  num::sin_cos(theta, u.im, u.re);
  return u;
}

// e^{j a} for a small angle, |a| <= 0.2 rad, by its Taylor series to a^4 / a^5 (error below
// 1e-7 at |a| = 0.2): the per-period advances of the ISR (|omega_e| h times a few periods), where a
// full sin/cos with its range reduction costs four times as much.
template <typename T>
inline Complex<T> unit_vector_small(T a) {
  const T a2 = a * a;
  const T c = T(1.0f) - a2 * (T(0.5f) - a2 * T(0.0416666667f));
  const T s = a * (T(1.0f) - a2 * (T(0.166666667f) - a2 * T(0.00833333333f)));
  return Complex<T>(c, s);
}

}  // namespace num
}  // namespace afo

#endif
