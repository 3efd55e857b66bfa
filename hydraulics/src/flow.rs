//! A component's flow between two ports, with its partial derivatives: what the
//! linearised-implicit pressure update needs from every component.

/// Flow from port `from` to port `to` and its slopes, possibly with a pilot port.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PortFlow {
    /// Flow from `from` to `to`, in m³/s.
    pub flow_m3_s: f64,
    /// ∂Q/∂p_from, in m³/s/Pa.
    pub d_from: f64,
    /// ∂Q/∂p_to, in m³/s/Pa.
    pub d_to: f64,
    /// ∂Q/∂p_pilot (pilot, load-sense or control port), in m³/s/Pa.
    pub d_pilot: f64,
    /// Relative opening α in [0, 1].
    pub opening: f64,
}

/// Width of the rounded corners of a spring-loaded opening, as a fraction of its band.
pub const CORNER_FRACTION: f64 = 0.01;

/// A spring-loaded opening α = (x − x₀)/k limited to [0, 1], and ∂α/∂x.
///
/// The two corners are rounded by parabolas over ±1 % of the band, so that α is C¹ and a
/// Newton iteration sees a slope next to a valve's closing and opening points (with a
/// sharp corner it can cycle across it). Away from the corners α is the spec's line.
#[inline]
pub(crate) fn spring_opening(x: f64, x0: f64, band: f64) -> (f64, f64) {
    let w = CORNER_FRACTION;
    let a = (x - x0) / band;
    if a <= -w {
        (0.0, 0.0)
    } else if a < w {
        ((a + w) * (a + w) / (4.0 * w), (a + w) / (2.0 * w * band))
    } else if a <= 1.0 - w {
        (a, 1.0 / band)
    } else if a < 1.0 + w {
        let r = 1.0 + w - a;
        (1.0 - r * r / (4.0 * w), r / (2.0 * w * band))
    } else {
        (1.0, 0.0)
    }
}

/// The flow of an orifice opened by its own pressure drop against a spring: α = (Δp − p*)/k
/// (check valve, eq. 2.58; relief valve, eq. 2.61), with ∂Q/∂Δp including the opening's slope.
#[inline]
pub(crate) fn pressure_opened_flow(
    orifice: &crate::orifice::Orifice,
    dp: f64,
    cracking: f64,
    band: f64,
) -> PortFlow {
    let (alpha, d_alpha) = spring_opening(dp, cracking, band);
    if alpha == 0.0 {
        return PortFlow::default();
    }
    let f = orifice.flow(alpha, dp);
    let d = f.conductance + f.per_opening * d_alpha;
    PortFlow {
        flow_m3_s: f.flow_m3_s,
        d_from: d,
        d_to: -d,
        d_pilot: 0.0,
        opening: alpha,
    }
}
