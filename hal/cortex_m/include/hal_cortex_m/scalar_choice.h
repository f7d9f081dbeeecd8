#ifndef AFODRIVE_HAL_CORTEX_M_SCALAR_CHOICE_H
#define AFODRIVE_HAL_CORTEX_M_SCALAR_CHOICE_H
// The scalar of the replay image, chosen by the CMake option AFO_SCALAR (float or fixed), which
// defines AFO_SCALAR_FIXED for the fixed-point build.
#include "numeric/fixed.h"

namespace afo {
namespace pil {
#if defined(AFO_SCALAR_FIXED) && AFO_SCALAR_FIXED
typedef num::Fixed<24> ReplayScalar;
#else
typedef float ReplayScalar;
#endif
}  // namespace pil
}  // namespace afo

#endif
