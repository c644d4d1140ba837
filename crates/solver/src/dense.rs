//! Small dense kernels on row-major slices (no allocation).
#![allow(clippy::needless_range_loop)] // index loops are the clearest form of these small dense kernels

/// In-place Cholesky `M = L·Lᵀ` of an `n × n` row-major matrix (lower
/// triangle overwritten with L). Returns false if not positive definite.
pub fn cholesky(m: &mut [f64], n: usize) -> bool {
    for j in 0..n {
        let mut d = m[j * n + j];
        for k in 0..j {
            d -= m[j * n + k] * m[j * n + k];
        }
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        m[j * n + j] = d;
        for i in j + 1..n {
            let mut s = m[i * n + j];
            for k in 0..j {
                s -= m[i * n + k] * m[j * n + k];
            }
            m[i * n + j] = s / d;
        }
    }
    true
}

/// Forward substitution `b ← L⁻¹·b` with the factor from [`cholesky`].
pub fn forward_subst(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let row = &l[i * n..i * n + i];
        let mut s = b[i];
        for (lk, bk) in row.iter().zip(b.iter()) {
            s -= lk * bk;
        }
        b[i] = s / l[i * n + i];
    }
}

/// Back substitution `b ← L⁻ᵀ·b` with the factor from [`cholesky`].
pub fn back_subst(l: &[f64], n: usize, b: &mut [f64]) {
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k * n + i] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
}

/// `y += a·x` on equal-length slices.
#[inline]
pub fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}
