//! The one seeded random-number generator: SplitMix64 (Steele, Lea and Flood 2014), the same
//! sequence for a seed on every machine. `fit` samples its starts with it; the tests and the
//! research crate draw their random inputs from it.

/// SplitMix64 from a seed.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// The generator of `seed` (any value, 0 included).
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`: the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A whole number in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// A length in `[0, max)` mm, in steps of `1 / per_mm` mm.
    pub fn mm_in_steps(&mut self, max: f64, per_mm: f64) -> f64 {
        self.below((max * per_mm).round() as usize) as f64 / per_mm
    }

    /// A length in `[0, max)` mm, in steps of 0.01 mm.
    pub fn mm(&mut self, max: f64) -> f64 {
        self.mm_in_steps(max, 100.0)
    }
}

#[cfg(test)]
mod tests {
    use super::Rng;

    #[test]
    fn the_generator_is_splitmix64() {
        // The reference outputs of SplitMix64 from seed 0.
        let mut r = Rng::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        let mut r = Rng::new(0);
        assert_eq!(
            r.unit(),
            (0xE220_A839_7B1D_CDAFu64 >> 11) as f64 / (1u64 << 53) as f64
        );
    }
}
