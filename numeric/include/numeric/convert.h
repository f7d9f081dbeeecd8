#ifndef AFODRIVE_NUMERIC_CONVERT_H
#define AFODRIVE_NUMERIC_CONVERT_H
// Conversion between the scalar types of two signal groups (firmware/scalar_groups.h): the
// estimator may run in a finer Q format than the controllers. C++03: a class template does the
// dispatch, since function templates cannot be partially specialised.
//
//   convert<To>(x)    float -> float: identity.
//                     Fixed<A> -> Fixed<B>, B > A: left shift by B - A, saturating to the range of
//                     Fixed<B> (as IQmath's _IQtoIQN with overflow mode on).
//                     Fixed<A> -> Fixed<B>, B < A: arithmetic right shift by A - B (truncating
//                     toward minus infinity, as _IQNtoIQ).
//                     the same type: identity.
#include <stdint.h>

#include "numeric/complex.h"
#include "numeric/fixed.h"

namespace afo {
namespace num {

template <typename To, typename From>
struct ScalarConverter;

template <typename T>
struct ScalarConverter<T, T> {
  static T apply(T x) { return x; }
};

namespace convert_detail {
template <int To, int From, bool Finer>
struct Shift;
template <int To, int From>
struct Shift<To, From, true> {  // more fraction bits: saturating left shift
  // The same value as saturating r 2^(To - From) in 64 bits, tested on r itself: two compares and
  // a shift instead of a 64-bit product and a 64-bit saturation (the estimator's inputs and the
  // control's reads of its outputs convert about ten values per ISR).
  static int32_t apply(int32_t r) {
    const int32_t hi = static_cast<int32_t>(2147483647 >> (To - From));
    const int32_t lo = -hi - 1;
    if (r > hi) return 2147483647;
    if (r < lo) return -2147483647 - 1;
    return r * (static_cast<int32_t>(1) << (To - From));  // |r| small enough: no overflow
  }
};
template <int To, int From>
struct Shift<To, From, false> {  // fewer fraction bits: truncating arithmetic right shift
  static int32_t apply(int32_t r) { return r >> (From - To); }
};
}  // namespace convert_detail

template <int To, int From>
struct ScalarConverter<Fixed<To>, Fixed<From> > {
  static Fixed<To> apply(Fixed<From> x) {
    return Fixed<To>::from_raw(convert_detail::Shift<To, From, (To > From)>::apply(x.raw()));
  }
};
template <int Q>
struct ScalarConverter<Fixed<Q>, Fixed<Q> > {
  static Fixed<Q> apply(Fixed<Q> x) { return x; }
};

template <typename To, typename From>
inline To convert(From x) {
  return ScalarConverter<To, From>::apply(x);
}

template <typename To, typename From>
inline Complex<To> convert_complex(const Complex<From>& z) {
  return Complex<To>(convert<To>(z.re), convert<To>(z.im));
}

}  // namespace num
}  // namespace afo

#endif
