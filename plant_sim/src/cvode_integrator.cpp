#include "cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace afo::plant {
namespace {

// CVODE warnings (e.g. a root function that is zero at a restart, which is the normal case for a
// current that has just been clamped to zero) are expected here; errors go to stderr.
void report_error(int code, const char* module, const char* function, char* msg, void*) {
  if (code == CV_WARNING) return;
  std::fprintf(stderr, "[%s %s] %s\n", module, function, msg);
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(PlantSystem& system, const IntegratorConfig& ic, int n_states, PlantStats& stats)
    : system_(system), stats_(stats), n_states_(n_states) {
  if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("plant: SUNContext_Create");
  y_ = N_VMake_Serial(n_states_, system_.y, ctx_);
  cv_ = CVodeCreate(CV_ADAMS, ctx_);
  if (!cv_) throw std::runtime_error("plant: CVodeCreate");
  N_VEnableFusedOps_Serial(y_, SUNTRUE);  // fewer, fused vector operations per step
  CVodeInit(cv_, rhs, system_.t, y_);
  // CVODE's WRMS norm runs over all n_states components; the quadratures have a huge atol and
  // contribute ~0, which would loosen the test on the core by sqrt(n_states/kCoreStates). Scale back.
  // The machine with iron loss adds psi_m (state.h), a core state after the quadratures.
  const bool magnetising_states = system_.machine.form() == Machine::Form::iron_loss;
  if (magnetising_states && n_states_ != kStateSize) throw std::logic_error("plant: psi_m must be integrated");
  const int core = kCoreStates + (magnetising_states ? 2 : 0);
  const double scale = std::sqrt(static_cast<double>(core) / n_states_);
  atol_ = N_VNew_Serial(n_states_, ctx_);
  double* a = N_VGetArrayPointer(atol_);
  a[kIAlpha] = a[kIBeta] = ic.atol_current * scale;
  a[kLamAlpha] = a[kLamBeta] = ic.atol_flux * scale;
  a[kOmegaM] = a[kThetaM] = ic.atol_speed * scale;
  a[kVdc] = 1e-5 * scale;
  for (int k = kCoreStates; k < n_states_; ++k) a[k] = 1e30;
  if (magnetising_states) a[kPsiMAlpha] = a[kPsiMBeta] = ic.atol_flux * scale;
  CVodeSVtolerances(cv_, ic.rtol * scale, atol_);
  CVodeSetUserData(cv_, this);
  CVodeSetErrHandlerFn(cv_, report_error, nullptr);
  CVodeSetMaxNumSteps(cv_, 1000000);
  nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
  CVodeSetNonlinearSolver(cv_, nls_);
}

CvodeIntegrator::~CvodeIntegrator() {
  if (cv_) CVodeFree(&cv_);
  if (nls_) SUNNonlinSolFree(nls_);
  if (atol_) N_VDestroy(atol_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

// The system writes all kStateSize derivatives; CVODE takes the first n_states.
int CvodeIntegrator::rhs(sunrealtype t, N_Vector y, N_Vector dy, void* user) {
  CvodeIntegrator& s = *static_cast<CvodeIntegrator*>(user);
  double dx[kStateSize];
  s.system_.rhs(t, N_VGetArrayPointer(y), dx);
  double* out = N_VGetArrayPointer(dy);
  for (int k = 0; k < s.n_states_; ++k) out[k] = dx[k];
  return 0;
}

int CvodeIntegrator::root(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  static_cast<CvodeIntegrator*>(user)->system_.roots(t, N_VGetArrayPointer(y), g);
  return 0;
}

void CvodeIntegrator::set_roots_active() {
  const int want = system_.any_root_needed() ? kRoots : 0;
  if (want != roots_active_) {
    CVodeRootInit(cv_, want, want ? root : nullptr);
    roots_active_ = want;
  }
}

void CvodeIntegrator::integrate_segment(double tb, bool reuse_first_step) {
  double& t = system_.t;
  int events = 0;
  for (;;) {
    if (tb - t <= 1e-13) { t = tb; return; }
    set_roots_active();
    CVodeReInit(cv_, t, y_);
    ++stats_.reinits;
    // CVODE's own first-step estimate costs several RHS evaluations and norms per restart.
    const double h0 = reuse_first_step ? h_first_ : 0.0;
    CVodeSetInitStep(cv_, h0 > 0.0 ? std::min(h0, tb - t) : 0.0);
    CVodeSetStopTime(cv_, tb);
    double tret = t;
    const int flag = CVode(cv_, tb, y_, &tret, CV_NORMAL);
    double h_init = 0.0;
    if (flag >= 0 && CVodeGetActualInitStep(cv_, &h_init) == CV_SUCCESS && h_init > 0.0 && h_init < 0.999 * (tb - t))
      h_first_ = h_init;
    long nst = 0, nfe = 0;
    CVodeGetNumSteps(cv_, &nst);
    CVodeGetNumRhsEvals(cv_, &nfe);
    stats_.solver_steps += static_cast<uint64_t>(nst);
    stats_.rhs_evals += static_cast<uint64_t>(nfe);
    if (flag < 0) throw std::runtime_error("plant: CVode failed, flag " + std::to_string(flag) + " at t=" + std::to_string(t));
    if (flag == CV_ROOT_RETURN) {
      t = tret;
      int rf[kRoots];
      CVodeGetRootInfo(cv_, rf);
      system_.handle_roots(rf);
      if (++events > 100000) throw std::runtime_error("plant: too many switching events (chattering)");
      continue;
    }
    t = tb;  // CV_TSTOP_RETURN: exactly at tb
    return;
  }
}

}  // namespace afo::plant
