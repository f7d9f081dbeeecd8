#ifndef AFODRIVE_HAL_C2000_DRIVERLIB_API_H
#define AFODRIVE_HAL_C2000_DRIVERLIB_API_H
// The one place that chooses between TI's driverlib (target build, cl2000 with C2000Ware on the
// include path) and the declaration-only stand-in (host compile check, tests/c2000, which defines
// AFO_C2000_DECL_ONLY=1).
#if defined(AFO_C2000_DECL_ONLY) && AFO_C2000_DECL_ONLY
#include "hal_c2000/driverlib_decl.h"
#define AFO_C2000_INTERRUPT
#else
#include "driverlib.h"
#include "device.h"
#define AFO_C2000_INTERRUPT __interrupt
#endif

#endif
