//! Hand-crafted descriptors for Baseline2 (the predecessor method, P2): a steered-BRIEF binary
//! descriptor as in ORB ([`orb`]) and a SIFT-like gradient histogram ([`sift`]), computed on the
//! same keypoints as the learned patches, with their distances.
//!
//! Both are single-scale (keypoints come from [`crate::keypoints`] at one scale) and both work on
//! the BT.601 luma. For the Linear(desc → h) node encoder of Baseline2,
//! [`BinaryDescriptor::to_signs`] unpacks the 256 bits to ±1 floats (ALGORITHM.md G2).

pub mod orb;
pub mod sift;

pub use orb::{OrbConfig, OrbExtractor};
pub use sift::{compute_sift, SiftConfig};

use crate::keypoints::Keypoint;

/// A 256-bit binary descriptor; bit `i` is bit `i % 8` of byte `i / 8`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct BinaryDescriptor(pub [u8; 32]);

impl BinaryDescriptor {
    /// Number of bits.
    pub const BITS: usize = 256;

    /// Whether bit `i` is set (`false` past the end).
    pub fn bit(&self, i: usize) -> bool {
        i < Self::BITS && self.0[i / 8] & (1 << (i % 8)) != 0
    }

    /// Hamming distance to another descriptor (0–256).
    pub fn hamming(&self, other: &BinaryDescriptor) -> u32 {
        hamming_distance(self, other)
    }

    /// The bits as ±1 floats (set → +1), for a linear layer.
    pub fn to_signs(&self) -> [f32; 256] {
        let mut signs = [-1.0f32; 256];
        for (i, sign) in signs.iter_mut().enumerate() {
            if self.bit(i) {
                *sign = 1.0;
            }
        }
        signs
    }
}

/// A SIFT-like descriptor: 4×4 cells × 8 orientations, unit L2 norm (or all zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiftDescriptor(pub [f32; 128]);

impl SiftDescriptor {
    /// Euclidean distance to another descriptor (0–2 for unit vectors).
    pub fn l2(&self, other: &SiftDescriptor) -> f32 {
        l2_distance(self, other)
    }
}

/// Number of differing bits.
pub fn hamming_distance(a: &BinaryDescriptor, b: &BinaryDescriptor) -> u32 {
    a.0.iter().zip(&b.0).map(|(x, y)| (x ^ y).count_ones()).sum()
}

/// Euclidean distance between two SIFT-like descriptors.
pub fn l2_distance(a: &SiftDescriptor, b: &SiftDescriptor) -> f32 {
    a.0.iter().zip(&b.0).map(|(x, y)| (x - y) * (x - y)).sum::<f32>().sqrt()
}

/// The pixel containing a keypoint, clamped to ±2²⁰ so arithmetic on it cannot overflow.
pub(crate) fn keypoint_pixel(keypoint: &Keypoint) -> (i64, i64) {
    const LIMIT: f32 = (1 << 20) as f32;
    let to_pixel = |v: f32| {
        if v.is_finite() {
            v.clamp(-LIMIT, LIMIT).floor() as i64
        } else {
            0
        }
    };
    (to_pixel(keypoint.x), to_pixel(keypoint.y))
}
