//! [`Adam`] with global gradient-norm clipping, written out so that its state (moments and
//! step count) can be saved in checkpoints and restored exactly.

use std::collections::{BTreeMap, HashMap};

use candle_core::backprop::GradStore;
use candle_core::{Tensor, Var};

use crate::error::{LearnError, Result};

/// Adam (Kingma & Ba) over a fixed, named set of variables.
#[derive(Debug)]
pub struct Adam {
    /// Learning rate.
    pub learning_rate: f64,
    /// β1 (0.9).
    pub beta1: f64,
    /// β2 (0.999).
    pub beta2: f64,
    /// ε (1e-8).
    pub epsilon: f64,
    step: u64,
    vars: Vec<(String, Var)>,
    first: Vec<Tensor>,
    second: Vec<Tensor>,
}

impl Adam {
    /// An optimiser for `vars` (name order), moments zero.
    pub fn new(vars: &BTreeMap<String, Var>, learning_rate: f64) -> Result<Self> {
        let vars: Vec<(String, Var)> = vars.iter().map(|(n, v)| (n.clone(), v.clone())).collect();
        let zeros = |v: &Var| v.as_tensor().zeros_like();
        let first = vars.iter().map(|(_, v)| zeros(v)).collect::<candle_core::Result<Vec<_>>>()?;
        let second = vars.iter().map(|(_, v)| zeros(v)).collect::<candle_core::Result<Vec<_>>>()?;
        Ok(Self { learning_rate, beta1: 0.9, beta2: 0.999, epsilon: 1e-8, step: 0, vars, first, second })
    }

    /// Steps taken.
    pub fn step_count(&self) -> u64 {
        self.step
    }

    /// One update from `grads`, after scaling them so that their global L2 norm is at most
    /// `clip` (no clipping for `clip ≤ 0`). Returns the norm before clipping. A non-finite
    /// norm skips the update and is an error.
    pub fn step(&mut self, grads: &GradStore, clip: f64) -> Result<f64> {
        let mut squared = 0.0f64;
        let mut present = Vec::with_capacity(self.vars.len());
        for (_, var) in &self.vars {
            let g = grads.get(var.as_tensor()).cloned();
            if let Some(g) = &g {
                squared += f64::from(g.sqr()?.sum_all()?.to_scalar::<f32>()?);
            }
            present.push(g);
        }
        let norm = squared.sqrt();
        if !norm.is_finite() {
            return Err(LearnError::InvalidConfig(format!("gradient norm is {norm}: training diverged")));
        }
        let scale = if clip > 0.0 && norm > clip { clip / norm } else { 1.0 };
        self.step += 1;
        let t = self.step as i32;
        let (c1, c2) = (1.0 - self.beta1.powi(t), 1.0 - self.beta2.powi(t));
        for (i, g) in present.into_iter().enumerate() {
            let Some(g) = g else { continue };
            let g = (g * scale)?;
            let m = ((&self.first[i] * self.beta1)? + (&g * (1.0 - self.beta1))?)?;
            let v = ((&self.second[i] * self.beta2)? + (g.sqr()? * (1.0 - self.beta2))?)?;
            let update = ((&m / c1)? / ((&v / c2)?.sqrt()? + self.epsilon)?)?;
            let var = &self.vars[i].1;
            var.set(&(var.as_tensor() - (update * self.learning_rate)?)?)?;
            self.first[i] = m;
            self.second[i] = v;
        }
        Ok(norm)
    }

    /// The moments as named tensors (`adam.m.NAME`, `adam.v.NAME`).
    pub fn state(&self) -> HashMap<String, Tensor> {
        let mut out = HashMap::new();
        for (i, (name, _)) in self.vars.iter().enumerate() {
            out.insert(format!("adam.m.{name}"), self.first[i].clone());
            out.insert(format!("adam.v.{name}"), self.second[i].clone());
        }
        out
    }

    /// Restores moments and step count saved by [`Adam::state`].
    pub fn restore(&mut self, tensors: &HashMap<String, Tensor>, step: u64) -> Result<()> {
        for (i, (name, var)) in self.vars.iter().enumerate() {
            for (key, slot) in
                [(format!("adam.m.{name}"), &mut self.first[i]), (format!("adam.v.{name}"), &mut self.second[i])]
            {
                let t = tensors
                    .get(&key)
                    .ok_or_else(|| LearnError::InvalidConfig(format!("optimizer state lacks {key}")))?;
                if t.dims() != var.dims() {
                    return Err(LearnError::InvalidConfig(format!("optimizer state {key} has the wrong shape")));
                }
                *slot = t.to_device(var.device())?;
            }
        }
        self.step = step;
        Ok(())
    }
}
