// Compile-only: numeric/fixed.h and the generic scalar/complex templates over Fixed<24> (and the
// other Q formats used by IQmath code) at C++03 with -pedantic-errors -Werror.
#include "numeric/fixed.h"
#include "numeric/scalar.h"
#include "numeric/complex.h"

namespace {
template <int Q>
int32_t exercise(afo::num::Fixed<Q> a, afo::num::Fixed<Q> b) {
  using namespace afo::num;
  typedef Fixed<Q> F;
  F r = a + b - a * b / (b + F(0.5f));
  r += -a;
  r = sat_add(r, a) + sat_sub(r, b) + sat_mul(a, b) + saturate(r, F(-1.0f), F(1.0f));
  r = r + sqrt(a) + sin(a) + cos(b) + atan2(a, b) + abs(b) + div(a, b);
  r = clamp(r, -b, b) + min_of(a, b) + max_of(a, b) + wrap_pi(r);
  const Complex<F> u = unit_vector(r);
  r = r + norm2(u) + q_convert<Q>(q_convert<16>(a));
  const bool ok = is_finite(r) && (a < b || a <= b || a > b || a >= b || a == b || a != b);
  return r.raw() + (ok ? 1 : 0) + static_cast<int32_t>(to_float(r));
}
}  // namespace

int32_t afo_fixed_cxx03_check(int32_t x) {
  return exercise(afo::num::Fixed<24>::from_raw(x), afo::num::Fixed<24>(0.25f)) +
         exercise(afo::num::Fixed<20>::from_raw(x), afo::num::Fixed<20>(0.25f)) +
         afo::num::atan2(afo::num::Fixed<29>::from_raw(x), afo::num::Fixed<29>(0.25f)).raw() +
         afo::num::sin(afo::num::Fixed<30>::from_raw(x)).raw();
}
