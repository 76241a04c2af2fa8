//! PLOT3D output (the paper's format): ASCII multi-block, whole, 3-D grid, one block per surface
//! patch with `nk = 1`.
//!
//! Layout (NASA PLOT3D "xyz" multi-block, formatted): the block count; one line `ni nj nk` per
//! block; then for each block all x (i fastest, then j, then k), all y, all z. Floats use Rust's
//! shortest round-trip formatting, so reading the file back is lossless.

use std::fmt::Write as _;

use crate::mesh::Mesh;

/// The mesh's patches as a formatted multi-block PLOT3D grid.
pub fn write(mesh: &Mesh) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", mesh.patches.len());
    for p in &mesh.patches {
        let _ = writeln!(s, "{} {} 1", p.ni, p.nj);
    }
    for p in &mesh.patches {
        for axis in 0..3 {
            for (k, q) in p.points.iter().enumerate() {
                let sep = if (k + 1) % 6 == 0 || k + 1 == p.points.len() {
                    '\n'
                } else {
                    ' '
                };
                let _ = write!(s, "{}{sep}", q[axis]);
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Deflections, Vehicle};

    #[test]
    fn round_trip_counts_and_values() {
        let m = Vehicle::default()
            .with_target_panels(500)
            .mesh(&Deflections::default());
        let text = write(&m);
        let mut tok = text.split_whitespace();
        let nb: usize = tok.next().unwrap().parse().unwrap();
        assert_eq!(nb, m.patches.len());
        let dims: Vec<(usize, usize, usize)> = (0..nb)
            .map(|_| {
                let mut n = || tok.next().unwrap().parse::<usize>().unwrap();
                (n(), n(), n())
            })
            .collect();
        for (p, d) in m.patches.iter().zip(&dims) {
            assert_eq!(*d, (p.ni, p.nj, 1));
            for axis in 0..3 {
                for q in &p.points {
                    let v: f64 = tok.next().unwrap().parse().unwrap();
                    assert_eq!(v, q[axis], "lossless round trip");
                }
            }
        }
        assert!(tok.next().is_none());
    }
}
