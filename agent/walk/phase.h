#pragma once
// The double linear inverted pendulum's phase (paper Section 3; utaustinvilla-walk.md 2.4;
// DESIGN 8). The phase phi is dimensionless: it advances by dt / phase_length each cycle and
// nominally spans [-0.5, 0.5]; k = sqrt(9806.65 / z_torso[mm]) multiplies phi, not seconds.

namespace agent::walk {

struct PhaseState {
  double phase = -0.5;       ///< phi, raw (dimensionless)
  double phase_start = -0.5;  ///< phi_start of the current step
  double phase_end = 0.5;     ///< phi_end of the current step
  bool left_swing = true;     ///< the left foot swings first
  bool operator==(const PhaseState&) const = default;
};

struct PhaseAdvance {
  PhaseState next;
  bool switched = false;  ///< the support foot changed this cycle
};

/// One cycle: phi += increment; when phi passed phi_end (strictly, as the released code) the
/// swing foot changes and the step restarts (DESIGN 8): alpha = 6 - cosh(0.5 k phi) with phi
/// the overshot phase; phi_start = -acosh(alpha) / (0.5 k) when alpha >= 1, else -0.5;
/// phi_end = 0.5 (phi_end - phi_start); phi = phi_start. The 6 makes the lateral shift
/// -1.5 + 0.5 cosh(0.5 k phi) continuous across the support exchange (shift_old(phi_end) =
/// -shift_new(phi_start)); slow sets settle near +-3.525/k (cosh = 3), fast ones (alpha < 1)
/// restart at -0.5 every step. (The paper prints alpha = 6 - cosh(k - 0.5 phi) and
/// phi_start = +acosh(alpha)/(0.5k); both are typos of the released rule.)
PhaseAdvance AdvancePhase(const PhaseState& state, double increment, double k);

/// The restart rule alone: the new (phi_start, phi_end) after a step that ended at `overshot`.
PhaseState RestartPhase(const PhaseState& state, double overshot, double k);

/// t = (phi - phi_start) / (phi_end - phi_start): the normalised time in [0, 1] that every
/// curve except the lateral pendulum uses.
double NormalisedTime(const PhaseState& state);

}  // namespace agent::walk
