//! Counter-based random numbers: every draw is a hash of its coordinates, so nothing has to be
//! carried from one draw to the next.

/// Domain of a draw, so that the noise and the gust never share a stream even with equal seeds.
#[derive(Clone, Copy)]
pub(crate) enum Stream {
    Noise = 1,
    GustFrequency = 2,
    GustPhase = 3,
}

/// SplitMix64's finalizer: a bijection of u64 whose output bits each depend on every input bit.
#[inline]
const fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Added before each round so that zero words do not map to zero.
const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// 64 random bits for the draw at `(stream, seed, a, b)`.
#[inline]
pub(crate) fn bits(stream: Stream, seed: i32, a: u64, b: u64) -> u64 {
    let mut h = mix((stream as u64).wrapping_add(GAMMA));
    for word in [seed as u32 as u64, a, b] {
        h = mix(h.wrapping_add(word).wrapping_add(GAMMA));
    }
    h
}

/// A uniform number in (0, 1], 53 bits: never 0, so its logarithm is finite.
#[inline]
pub(crate) fn uniform_open0(bits: u64) -> f64 {
    ((bits >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal number from two independent 64-bit draws (Box-Muller, cosine branch).
#[inline]
pub(crate) fn standard_normal(bits_radius: u64, bits_angle: u64) -> f64 {
    let r = libm::sqrt(-2.0 * libm::log(uniform_open0(bits_radius)));
    r * libm::cos(core::f64::consts::TAU * uniform_open0(bits_angle))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_coordinate_changes_the_bits() {
        let base = bits(Stream::Noise, 1, 10, 3);
        assert_ne!(base, bits(Stream::GustPhase, 1, 10, 3));
        assert_ne!(base, bits(Stream::Noise, 2, 10, 3));
        assert_ne!(base, bits(Stream::Noise, 1, 11, 3));
        assert_ne!(base, bits(Stream::Noise, 1, 10, 4));
        assert_eq!(base, bits(Stream::Noise, 1, 10, 3));
    }

    #[test]
    fn uniforms_stay_inside_the_open_interval() {
        assert_eq!(uniform_open0(0), 1.0 / (1u64 << 53) as f64);
        assert_eq!(uniform_open0(u64::MAX), 1.0);
        assert!(standard_normal(0, 0).is_finite());
    }
}
