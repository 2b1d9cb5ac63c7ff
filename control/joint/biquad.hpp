#pragma once
// A second-order filter H(s) = (b2 s^2 + b1 s + b0) / (a2 s^2 + a1 s + a0)
// discretised with the bilinear (Tustin) map s = (2/T)(1 - z^-1)/(1 + z^-1),
// run in transposed direct form II. No trigonometry (no prewarping): the
// filters of the joint loop sit far below the Nyquist rate, where the
// frequency warping of Tustin is small, and plain arithmetic gives the same
// coefficients on the host and the Cortex-M4.
namespace wbc::control {

template <typename Scalar>
struct ContinuousBiquad {
  Scalar b2, b1, b0;
  Scalar a2, a1, a0;
};

template <typename Scalar>
class TustinBiquad {
 public:
  TustinBiquad() = default;
  /// False (filter left as a pass-through of zero) when the discrete
  /// denominator would be singular.
  bool Configure(const ContinuousBiquad<Scalar>& h, Scalar sample_time_s) {
    const Scalar k = Scalar(2) / sample_time_s;
    const Scalar k2 = k * k;
    const Scalar d0 = h.a2 * k2 + h.a1 * k + h.a0;
    if (!(d0 > Scalar(0) || d0 < Scalar(0))) return false;
    n0_ = (h.b2 * k2 + h.b1 * k + h.b0) / d0;
    n1_ = (Scalar(2) * h.b0 - Scalar(2) * h.b2 * k2) / d0;
    n2_ = (h.b2 * k2 - h.b1 * k + h.b0) / d0;
    d1_ = (Scalar(2) * h.a0 - Scalar(2) * h.a2 * k2) / d0;
    d2_ = (h.a2 * k2 - h.a1 * k + h.a0) / d0;
    Reset();
    return true;
  }
  Scalar Step(Scalar input) {
    const Scalar output = n0_ * input + s1_;
    s1_ = n1_ * input - d1_ * output + s2_;
    s2_ = n2_ * input - d2_ * output;
    return output;
  }
  /// Puts the filter at the steady state of a constant input.
  void Reset(Scalar steady_input = Scalar(0)) {
    // At steady state y = G(1) u with G(1) = (n0 + n1 + n2) / (1 + d1 + d2).
    const Scalar dc_gain = (n0_ + n1_ + n2_) / (Scalar(1) + d1_ + d2_);
    const Scalar y = dc_gain * steady_input;
    s2_ = n2_ * steady_input - d2_ * y;
    s1_ = y - n0_ * steady_input;
  }

 private:
  Scalar n0_ = Scalar(0), n1_ = Scalar(0), n2_ = Scalar(0);
  Scalar d1_ = Scalar(0), d2_ = Scalar(0);
  Scalar s1_ = Scalar(0), s2_ = Scalar(0);
};

}  // namespace wbc::control
