// Must NOT compile: the scalar operations of numeric/scalar.h exist only for the scalar types that
// specialise num::ScalarOps (float, Fixed<Q>). A double argument is a compile error, not a silent
// computation in float (tests/numeric/CMakeLists.txt runs the compiler on this file and expects the
// error to name ScalarOps<double>).
#include "numeric/scalar.h"

double half_root(double x) { return afo::num::sqrt(x) * 0.5; }
