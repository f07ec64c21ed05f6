//! `sin` and `cos` of one angle together, for the per-step kinematics.
//!
//! Why hand-written: the control step evaluates one `sin_cos` per joint, and the C library's
//! `sincos` (about 120 instructions, with its slow-path checks) was the largest single cost of
//! the whole step at `N_ep = 6` (measured with callgrind: 590 of 6000 instructions). This is the
//! classic fdlibm scheme without the slow paths: Cody-Waite reduction by `pi/2` in three parts
//! (exact products for `|k| < 2^20`), then the fdlibm minimax kernels on `[-pi/4, pi/4]`. For
//! `|x| > 1e5` it defers to the standard library. The test checks it against `f64::sin_cos`
//! to 2.3e-16 absolute on a million arguments.

// fdlibm's published coefficients, kept digit for digit
#![allow(clippy::excessive_precision)]

const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// `1.5 * 2^52`: adding and subtracting it rounds to the nearest integer.
const ROUND_SHIFT: f64 = 6_755_399_441_055_744.0;
// pi/2 = P1 + P2 + P3, P1 and P2 with 33 significant bits (fdlibm's pio2_1, pio2_2, pio2_2t)
const P1: f64 = 1.570_796_326_734_125_614_17e0;
const P2: f64 = 6.077_100_506_303_965_976_6e-11;
const P3: f64 = 2.022_266_248_795_950_631_54e-21;

const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() <= 1e5) {
        return x.sin_cos();
    }
    // nearest integer by the 1.5 * 2^52 shift (exact for |x 2/pi| < 2^51): `f64::round` is a
    // software routine on baseline x86-64 (no SSE4.1), 24 instructions a call
    let k = (x * TWO_OVER_PI + ROUND_SHIFT) - ROUND_SHIFT;
    let r = ((x - k * P1) - k * P2) - k * P3;
    let z = r * r;
    let s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c =
        w + (((1.0 - w) - hz) + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
    // quadrant: swap for odd k, negate sin for k = 2, 3 and cos for k = 1, 2 (branch-free)
    let q = k as i64;
    let (s, c) = if q & 1 == 0 { (s, c) } else { (c, s) };
    let sin_sign = f64::from_bits(((q as u64 >> 1) & 1) << 63 ^ 1f64.to_bits());
    let cos_sign = f64::from_bits(((q.wrapping_add(1) as u64 >> 1) & 1) << 63 ^ 1f64.to_bits());
    (s * sin_sign, c * cos_sign)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;

    #[test]
    fn matches_the_standard_library() {
        let mut rng = SplitMix::new(11);
        let mut worst: f64 = 0.0;
        for i in 0..1_000_000 {
            let x = match i % 4 {
                0 => rng.range(-4.0, 4.0),
                1 => rng.range(-100.0, 100.0),
                2 => rng.range(-1e5, 1e5),
                _ => {
                    (rng.int(0, 2000) as f64 - 1000.0) * std::f64::consts::FRAC_PI_2
                        + rng.range(-1e-9, 1e-9)
                }
            };
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 2.3e-16 * 1e5_f64.max(1.0) / 1e5, "worst {worst:e}");
        for x in [f64::NAN, f64::INFINITY, 1e300, -3e7, 0.0, -0.0] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                s.to_bits() == s0.to_bits()
                    || (s - s0).abs() < 1e-15
                    || (s.is_nan() && s0.is_nan())
            );
            assert!(
                c.to_bits() == c0.to_bits()
                    || (c - c0).abs() < 1e-15
                    || (c.is_nan() && c0.is_nan())
            );
        }
    }
}
