//! Tabulation in s = sin δ shared by the families: piecewise four-point cubics
//! ([`UniformCubic`]) on contiguous segments, with a square-root map on a segment that ends
//! where the function has a square-root behaviour (s → ±1, shock detachment).

use ahv_gas::table::UniformCubic;

/// How a table segment maps s to its table variable.
#[derive(Clone, Copy, Debug)]
pub(super) enum Map {
    /// x = s.
    Linear,
    /// x = √(s − anchor) (square-root behaviour at an anchor below the segment).
    SqrtAbove(f64),
    /// x = √(anchor − s) (square-root behaviour at an anchor above the segment).
    SqrtBelow(f64),
}

impl Map {
    #[inline(always)]
    fn x(self, s: f64) -> f64 {
        match self {
            Map::Linear => s,
            Map::SqrtAbove(a) => (s - a).max(0.0).sqrt(),
            Map::SqrtBelow(a) => (a - s).max(0.0).sqrt(),
        }
    }
    fn s(self, x: f64) -> f64 {
        match self {
            Map::Linear => x,
            Map::SqrtAbove(a) => a + x * x,
            Map::SqrtBelow(a) => a - x * x,
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct Segment {
    hi: f64,
    map: Map,
    table: UniformCubic,
}

/// A function of s = sin δ tabulated piecewise on contiguous segments [b0, b1], [b1, b2], ...
#[derive(Clone, Debug)]
pub(super) struct SinTable {
    pub(super) segs: Vec<Segment>,
}

const NODES: usize = 257;

impl SinTable {
    /// Tabulates `f` on the segments given by `(lo, hi, map)`, contiguous and increasing.
    pub(super) fn build(segs: &[(f64, f64, Map)], f: impl Fn(f64) -> f64) -> Self {
        let segs = segs
            .iter()
            .map(|&(a, b, map)| {
                let (xa, xb) = (map.x(a), map.x(b));
                let (x0, x1) = if xa <= xb { (xa, xb) } else { (xb, xa) };
                let ys: Vec<f64> = (0..NODES)
                    .map(|j| {
                        let x = x0 + (x1 - x0) * j as f64 / (NODES - 1) as f64;
                        // Keep the end points exact (no rounding through the map).
                        let s = if j == 0 {
                            if xa <= xb { a } else { b }
                        } else if j == NODES - 1 {
                            if xa <= xb { b } else { a }
                        } else {
                            map.s(x)
                        };
                        f(s)
                    })
                    .collect();
                Segment {
                    hi: b,
                    map,
                    table: UniformCubic::from_samples(x0, x1, &ys),
                }
            })
            .collect();
        Self { segs }
    }

    /// The tabulated value (`s` within [lo, last hi]; clamped otherwise).
    #[inline(always)]
    pub(super) fn eval(&self, s: f64) -> f64 {
        for seg in &self.segs {
            if s <= seg.hi {
                return seg.table.eval(seg.map.x(s));
            }
        }
        let last = &self.segs[self.segs.len() - 1];
        last.table.eval(last.map.x(last.hi))
    }
}

/// Builds the contiguous segment list for [lo, hi] split at `breaks`, with a square-root map on
/// a segment ending at s = ±1 or at `fold` (a detachment angle).
pub(super) fn segments(
    lo: f64,
    hi: f64,
    breaks: &[f64],
    fold: Option<f64>,
) -> Vec<(f64, f64, Map)> {
    let mut pts = vec![lo];
    pts.extend(breaks.iter().copied().filter(|&b| b > lo && b < hi));
    pts.push(hi);
    pts.dedup();
    pts.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let map = if b >= 1.0 || fold.is_some_and(|f| b >= f) {
                Map::SqrtBelow(b)
            } else if a <= -1.0 {
                Map::SqrtAbove(a)
            } else {
                Map::Linear
            };
            (a, b, map)
        })
        .collect()
}
