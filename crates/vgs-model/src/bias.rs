//! A bias added to every row ([`add_bias`]), and a per-column scale and shift
//! ([`scale_shift`], a layer norm's affine step), with backward passes that sum the
//! gradient's columns in one sweep.
//!
//! Why not `x.broadcast_add(bias)`: its backward (candle 0.11) fills a zero tensor of `x`'s
//! shape for the broadcast view, adds the gradient into it, then sums it over the rows with a
//! reduction that does two integer divisions per element (candle's path for a reduction
//! that is not over the last dimension). `perf` on `vgs learn` (Sorting, session 16) put
//! 12 % of the training's samples in that reduction, and as much again in the zero tensors
//! and additions. Here the forward pass is the same addition, and the backward pass hands the
//! gradient through for `x` and sums its rows for the bias in the same order as candle's
//! reduction (row after row, from +0; candle sums `0 + G` where this sums `G`, and the two
//! differ only in the sign of a zero term, which a sum that starts from +0 cannot keep).
//! [`scale_shift`] does the same for `x.broadcast_mul(scale).broadcast_add(shift)`: its
//! backward pass computes what candle's two broadcasts compute, `(0 + G)·scale` for `x`,
//! the column sums of `(0 + G)·x` and of `G` for the scale and the shift.
//!
//! **When the values are the same to the bit** (tests below; the trained Sorting model's
//! SHA-256 is unchanged): always for the forward pass. For the gradients, when the bias, the
//! scale and the shift are leaves of the graph (variables or constants, as every layer of
//! this crate passes them) and `x` is contiguous: then the custom node hands its gradients
//! on at the point of the backward pass where the broadcasts' nodes did. Otherwise — a bias
//! computed from `x` itself, a strided `x`, other devices, dtypes or ranks, an empty row —
//! both functions fall back to the broadcasts, which is also what keeps gradients that
//! several consumers add up in candle's order. The backward passes run without a graph of
//! their own, so gradients of gradients are not supported through the fast path.

use candle_core::{CpuStorage, CustomOp1, CustomOp2, CustomOp3, DType, Layout, Shape, Tensor};

use crate::error::Result;

/// `x + bias` for `x` `[rows, n]` and `bias` `[n]`.
pub fn add_bias(x: &Tensor, bias: &Tensor) -> Result<Tensor> {
    let fits = fast_path(x, &[bias])?;
    if !fits {
        return Ok(x.broadcast_add(bias)?);
    }
    Ok(x.apply_op2(&bias.contiguous()?, BiasAdd)?)
}

/// `x ⊙ scale + shift` for `x` `[rows, n]` and `scale`, `shift` `[n]` (the product rounded,
/// then the sum, as the two broadcasts compute it).
pub fn scale_shift(x: &Tensor, scale: &Tensor, shift: &Tensor) -> Result<Tensor> {
    let fits = fast_path(x, &[scale, shift])?;
    if !fits {
        return Ok(x.broadcast_mul(scale)?.broadcast_add(shift)?);
    }
    Ok(x.apply_op3(&scale.contiguous()?, &shift.contiguous()?, ScaleShift)?)
}

/// Whether the custom ops give candle's values and gradients to the bit here (module docs):
/// a contiguous CPU `f32` `x` `[rows, n]`, `n > 0`, and leaf `f32` vectors of length `n`.
fn fast_path(x: &Tensor, columns: &[&Tensor]) -> Result<bool> {
    if !(x.device().is_cpu() && x.dtype() == DType::F32 && x.rank() == 2 && x.is_contiguous() && x.dim(1)? > 0) {
        return Ok(false);
    }
    let n = x.dim(1)?;
    for c in columns {
        let leaf = c.is_variable() || !c.track_op();
        if !(leaf && c.dtype() == DType::F32 && c.rank() == 1 && c.dim(0)? == n) {
            return Ok(false);
        }
    }
    Ok(true)
}

/// The contiguous `f32` values of a CPU storage under a layout.
fn contiguous_f32<'a>(storage: &'a CpuStorage, layout: &Layout, op: &str) -> candle_core::Result<&'a [f32]> {
    let CpuStorage::F32(values) = storage else { candle_core::bail!("{op}: f32 only") };
    let Some((start, end)) = layout.contiguous_offsets() else { candle_core::bail!("{op}: contiguous input only") };
    Ok(&values[start..end])
}

struct BiasAdd;

impl CustomOp2 for BiasAdd {
    fn name(&self) -> &'static str {
        "vgs-bias-add"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let (x, bias) = (contiguous_f32(s1, l1, self.name())?, contiguous_f32(s2, l2, self.name())?);
        let n = bias.len();
        if n == 0 || x.len() % n != 0 {
            candle_core::bail!("{}: {} values do not form rows of {n}", self.name(), x.len())
        }
        let mut out = Vec::with_capacity(x.len());
        for row in x.chunks_exact(n) {
            out.extend(row.iter().zip(bias).map(|(v, b)| v + b));
        }
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }

    fn bwd(
        &self,
        _x: &Tensor,
        _bias: &Tensor,
        _sum: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>)> {
        let bias_grad = grad.contiguous()?.apply_op1_no_bwd(&ColumnSum)?;
        Ok((Some(grad.clone()), Some(bias_grad)))
    }
}

struct ScaleShift;

impl CustomOp3 for ScaleShift {
    fn name(&self) -> &'static str {
        "vgs-scale-shift"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
        s3: &CpuStorage,
        l3: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let name = self.name();
        let (x, scale, shift) =
            (contiguous_f32(s1, l1, name)?, contiguous_f32(s2, l2, name)?, contiguous_f32(s3, l3, name)?);
        let n = scale.len();
        if n == 0 || shift.len() != n || x.len() % n != 0 {
            candle_core::bail!("{name}: {} values do not form rows of {n}", x.len())
        }
        let mut out = Vec::with_capacity(x.len());
        for row in x.chunks_exact(n) {
            out.extend(row.iter().zip(scale).zip(shift).map(|((v, a), b)| v * a + b));
        }
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }

    fn bwd(
        &self,
        x: &Tensor,
        scale: &Tensor,
        _shift: &Tensor,
        _out: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>, Option<Tensor>)> {
        let grad = grad.contiguous()?;
        let (x, scale) = (x.detach().contiguous()?, scale.detach().contiguous()?);
        // The product's gradient as candle's gradient store holds it: 0 + G.
        let product_grad = grad.apply_op1_no_bwd(&PlusZero)?;
        let x_grad = product_grad.broadcast_mul(&scale)?;
        let scale_grad = (product_grad * x)?.apply_op1_no_bwd(&ColumnSum)?;
        let shift_grad = grad.apply_op1_no_bwd(&ColumnSum)?;
        Ok((Some(x_grad), Some(scale_grad), Some(shift_grad)))
    }
}

/// `0 + v` elementwise (what candle's gradient store makes of a gradient: the same value,
/// with a negative zero turned positive).
struct PlusZero;

impl CustomOp1 for PlusZero {
    fn name(&self) -> &'static str {
        "vgs-plus-zero"
    }

    fn cpu_fwd(&self, storage: &CpuStorage, layout: &Layout) -> candle_core::Result<(CpuStorage, Shape)> {
        let values = contiguous_f32(storage, layout, self.name())?;
        Ok((CpuStorage::F32(values.iter().map(|v| 0.0 + v).collect()), layout.shape().clone()))
    }
}

/// `[rows, n]` → `[n]`: each column summed from zero, row after row (candle's order).
struct ColumnSum;

impl CustomOp1 for ColumnSum {
    fn name(&self) -> &'static str {
        "vgs-column-sum"
    }

    fn cpu_fwd(&self, storage: &CpuStorage, layout: &Layout) -> candle_core::Result<(CpuStorage, Shape)> {
        let (_, n) = layout.shape().dims2()?;
        let values = contiguous_f32(storage, layout, self.name())?;
        let mut sums = vec![0.0f32; n];
        if n > 0 {
            for row in values.chunks_exact(n) {
                for (sum, v) in sums.iter_mut().zip(row) {
                    *sum += v;
                }
            }
        }
        Ok((CpuStorage::F32(sums), Shape::from(n)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn bits(t: &Tensor) -> Vec<u32> {
        t.flatten_all()
            .and_then(|t| t.to_vec1::<f32>())
            .map(|v| v.iter().map(|x| x.to_bits()).collect())
            .unwrap_or_default()
    }

    /// Values over six decades, with some zeros of both signs (the sign of a zero is where a
    /// gradient store's `0 + G` differs from `G`).
    fn draw(count: usize, rng: &mut ChaCha8Rng) -> Vec<f32> {
        (0..count)
            .map(|i| match i % 13 {
                5 => -0.0,
                9 => 0.0,
                _ => rng.random_range(-3.0f32..3.0) * 10f32.powi(rng.random_range(-3..3)),
            })
            .collect()
    }

    /// `ours` and `theirs`, functions of `vars`, agree to the bit in value and in every
    /// variable's gradient of `Σ tanh(y ⊙ upstream)` (a non-trivial upstream gradient).
    fn assert_same(ours: &Tensor, theirs: &Tensor, vars: &[&Var], upstream: &Tensor, label: &str) -> Result<()> {
        assert_eq!(bits(ours), bits(theirs), "values {label}");
        let loss = |y: &Tensor| -> Result<Tensor> { Ok((y * upstream)?.tanh()?.sum_all()?) };
        let (g_ours, g_theirs) = (loss(ours)?.backward()?, loss(theirs)?.backward()?);
        for var in vars {
            let (a, b) = (g_ours.get(var.as_tensor()), g_theirs.get(var.as_tensor()));
            assert!(a.is_some() && b.is_some(), "both have a gradient ({label})");
            assert_eq!(a.map(bits), b.map(bits), "gradient {label}");
        }
        Ok(())
    }

    #[test]
    fn values_and_gradients_equal_broadcast_add_to_the_bit() -> Result<()> {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for (rows, n) in [(1, 1), (3, 5), (257, 16), (4_000, 33)] {
            let x = Var::from_vec(draw(rows * n, &mut rng), (rows, n), &Device::Cpu)?;
            let bias = Var::from_vec(draw(n, &mut rng), n, &Device::Cpu)?;
            let upstream = Tensor::from_vec(draw(rows * n, &mut rng), (rows, n), &Device::Cpu)?;
            let ours = add_bias(x.as_tensor(), bias.as_tensor())?;
            let theirs = x.as_tensor().broadcast_add(bias.as_tensor())?;
            assert_same(&ours, &theirs, &[&x, &bias], &upstream, &format!("{rows}×{n}"))?;
        }
        Ok(())
    }

    #[test]
    fn scale_shift_equals_the_two_broadcasts_to_the_bit() -> Result<()> {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for (rows, n) in [(1, 1), (3, 5), (257, 16), (4_000, 64)] {
            let x = Var::from_vec(draw(rows * n, &mut rng), (rows, n), &Device::Cpu)?;
            let scale = Var::from_vec(draw(n, &mut rng), n, &Device::Cpu)?;
            let shift = Var::from_vec(draw(n, &mut rng), n, &Device::Cpu)?;
            let upstream = Tensor::from_vec(draw(rows * n, &mut rng), (rows, n), &Device::Cpu)?;
            let ours = scale_shift(x.as_tensor(), scale.as_tensor(), shift.as_tensor())?;
            let theirs = x.as_tensor().broadcast_mul(scale.as_tensor())?.broadcast_add(shift.as_tensor())?;
            assert_same(&ours, &theirs, &[&x, &scale, &shift], &upstream, &format!("{rows}×{n}"))?;
        }
        Ok(())
    }

    #[test]
    fn other_shapes_fall_back_to_broadcast_add() -> Result<()> {
        let x = Tensor::arange(0f32, 24.0, &Device::Cpu)?.reshape((2, 3, 4))?;
        let bias = Tensor::new(&[1f32, 2.0, 3.0, 4.0], &Device::Cpu)?;
        assert_eq!(bits(&add_bias(&x, &bias)?), bits(&x.broadcast_add(&bias)?));
        // A bias of the wrong size takes the fallback, whose error candle reports.
        let wrong = Tensor::new(&[1f32, 2.0], &Device::Cpu)?;
        assert!(add_bias(&x.reshape((6, 4))?, &wrong).is_err(), "a bias of the wrong size is an error");
        // Empty rows: the broadcasts' `[r, 0]`, not an error.
        let empty = Tensor::zeros((3, 0), DType::F32, &Device::Cpu)?;
        let none = Tensor::zeros(0, DType::F32, &Device::Cpu)?;
        assert_eq!(add_bias(&empty, &none)?.dims(), &[3, 0]);
        assert_eq!(scale_shift(&empty, &none, &none)?.dims(), &[3, 0]);
        Ok(())
    }
}
