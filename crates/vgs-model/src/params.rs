//! [`ParamStore`]: the named trainable tensors of a network, initialised from a seeded RNG.
//!
//! candle's CPU random generator cannot be seeded, so every initial value is drawn here from a
//! `ChaCha8Rng` and copied into a [`Var`]. Layers register their tensors under dotted names
//! (the names of the weights file, listed in the crate docs); the store keeps them in name
//! order, which is also the order an optimiser sees them in.

use std::collections::BTreeMap;

use candle_core::{Device, Tensor, Var};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::{ModelError, Result};

/// How a new tensor is filled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Init {
    /// Every value is this constant.
    Const(f32),
    /// Uniform in `[−bound, bound]` (PyTorch's default for linear and convolution layers
    /// uses `bound = 1/√fan_in`).
    Uniform(f32),
}

/// Named trainable tensors.
#[derive(Debug)]
pub struct ParamStore {
    vars: BTreeMap<String, Var>,
    rng: ChaCha8Rng,
    device: Device,
}

impl ParamStore {
    /// An empty store whose initial values come from `seed`.
    pub fn new(seed: u64, device: &Device) -> Self {
        Self { vars: BTreeMap::new(), rng: ChaCha8Rng::seed_from_u64(seed), device: device.clone() }
    }

    /// The device tensors live on.
    pub fn device(&self) -> &Device {
        &self.device
    }

    /// Registers a new tensor `name` of `shape` filled by `init`, returning the tensor the
    /// layer uses (it shares storage with the stored [`Var`]).
    pub fn add(&mut self, name: &str, shape: &[usize], init: Init) -> Result<Tensor> {
        if self.vars.contains_key(name) {
            return Err(ModelError::InvalidConfig(format!("parameter {name} registered twice")));
        }
        let count: usize = shape.iter().product();
        let values: Vec<f32> = match init {
            Init::Const(c) => vec![c; count],
            Init::Uniform(bound) => (0..count).map(|_| self.rng.random_range(-1.0f32..=1.0) * bound).collect(),
        };
        let var = Var::from_tensor(&Tensor::from_vec(values, shape, &self.device)?)?;
        let tensor = var.as_tensor().clone();
        self.vars.insert(name.to_string(), var);
        Ok(tensor)
    }

    /// The variables, by name.
    pub fn vars(&self) -> &BTreeMap<String, Var> {
        &self.vars
    }

    /// The variable `name`.
    pub fn get(&self, name: &str) -> Option<&Var> {
        self.vars.get(name)
    }

    /// Total number of scalar parameters.
    pub fn parameter_count(&self) -> usize {
        self.vars.values().map(|v| v.elem_count()).sum()
    }
}
