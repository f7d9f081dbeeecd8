#pragma once
// A scalar type that counts its operations: Counted<B> behaves exactly as B (float or a Q format,
// every result bit for bit) and adds one to a per-thread counter for every arithmetic operation,
// comparison, conversion and ScalarOps call. The firmware is a template over its scalar, so
// afo::fw::Drive<Counted<B>> is the unchanged firmware with a deterministic measure of its work
// per ISR: a step counter, independent of the host's speed (tests/faults/test_isr_any_input.cpp).
// A count above OpCounter::limit throws OpLimitExceeded, so a loop that does not end is a test
// failure, not a hang.
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "firmware/scalar_groups.h"
#include "numeric/convert.h"
#include "numeric/fixed.h"
#include "numeric/scalar.h"

namespace afo::test {

struct OpCounter {
  static inline thread_local uint64_t count = 0;
  static inline thread_local uint64_t limit = std::numeric_limits<uint64_t>::max();
};

struct OpLimitExceeded : std::runtime_error {
  OpLimitExceeded() : std::runtime_error("operation limit exceeded: the ISR did not return within its budget") {}
};

inline void count_op() {
  if (++OpCounter::count > OpCounter::limit) throw OpLimitExceeded();
}

template <typename B>
class Counted {
 public:
  Counted() : v_() {}
  explicit Counted(float x) : v_(B(x)) { count_op(); }
  static Counted of(B b) {
    Counted c;
    c.v_ = b;
    return c;
  }
  B base() const { return v_; }

  Counted operator-() const { return op(-v_); }
  Counted operator+(Counted b) const { return op(v_ + b.v_); }
  Counted operator-(Counted b) const { return op(v_ - b.v_); }
  Counted operator*(Counted b) const { return op(v_ * b.v_); }
  Counted operator/(Counted b) const { return op(v_ / b.v_); }
  Counted& operator+=(Counted b) { return *this = *this + b; }
  Counted& operator-=(Counted b) { return *this = *this - b; }
  Counted& operator*=(Counted b) { return *this = *this * b; }
  Counted& operator/=(Counted b) { return *this = *this / b; }
  bool operator==(Counted b) const { return cmp(v_ == b.v_); }
  bool operator!=(Counted b) const { return cmp(v_ != b.v_); }
  bool operator<(Counted b) const { return cmp(v_ < b.v_); }
  bool operator<=(Counted b) const { return cmp(v_ <= b.v_); }
  bool operator>(Counted b) const { return cmp(v_ > b.v_); }
  bool operator>=(Counted b) const { return cmp(v_ >= b.v_); }

 private:
  static Counted op(B r) {
    count_op();
    return of(r);
  }
  static bool cmp(bool r) {
    count_op();
    return r;
  }
  B v_;
};

}  // namespace afo::test

namespace afo::num {

template <typename B>
struct ScalarOps<afo::test::Counted<B>> {
  using C = afo::test::Counted<B>;
  using O = ScalarOps<B>;
  static C sqrt(C x) { return op(O::sqrt(x.base())); }
  static C abs(C x) { return op(O::abs(x.base())); }
  static void sin_cos(C theta, C& s, C& c) {
    B bs, bc;
    O::sin_cos(theta.base(), bs, bc);
    afo::test::count_op();
    s = C::of(bs);
    c = C::of(bc);
  }
  static C atan2(C y, C x) { return op(O::atan2(y.base(), x.base())); }
  static float to_float(C x) {
    afo::test::count_op();
    return O::to_float(x.base());
  }
  static C times_int(C step, int32_t n) { return op(O::times_int(step.base(), n)); }
  static C div(C a, C b) { return op(O::div(a.base(), b.base())); }
  static bool is_finite(C x) {
    afo::test::count_op();
    return O::is_finite(x.base());
  }
  static C reduce_angle(C x) { return op(O::reduce_angle(x.base())); }

 private:
  static C op(B r) {
    afo::test::count_op();
    return C::of(r);
  }
};

template <typename To, typename From>
struct ScalarConverter<afo::test::Counted<To>, afo::test::Counted<From>> {
  static afo::test::Counted<To> apply(afo::test::Counted<From> x) {
    afo::test::count_op();
    return afo::test::Counted<To>::of(ScalarConverter<To, From>::apply(x.base()));
  }
};
template <typename T>
struct ScalarConverter<afo::test::Counted<T>, afo::test::Counted<T>> {
  static afo::test::Counted<T> apply(afo::test::Counted<T> x) { return x; }
};

}  // namespace afo::num

namespace afo::fw {

// The estimator group's scalar of the counted Q24 build: the counted Q27 (firmware/scalar_groups.h).
template <>
struct EstimatorScalar<afo::test::Counted<afo::num::Fixed<24>>> {
  typedef afo::test::Counted<afo::num::Fixed<kEstimatorQ>> type;
};

}  // namespace afo::fw
