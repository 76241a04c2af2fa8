//! STL input and output.
//!
//! Output: binary STL (80-byte header, u32 triangle count, per triangle the unit normal and three
//! vertices as little-endian f32, a zero u16 attribute). Input: binary or ASCII STL; the result
//! is one component (`mesh`, aerodynamic, kind Body) whose vertices are welded where their f32
//! coordinates are equal; zero-area triangles are dropped (they have no normal).
//!
//! Input is checked: a binary file whose size does not match its triangle count, an ASCII file
//! cut short (a facet without `endfacet`, no `endsolid`), a non-finite coordinate or a file of
//! zero-area facets only is an error; [`read_checked`] also returns what was accepted with a
//! caveat ([`StlReport`]: zero-area facets dropped, boundary, non-manifold and misoriented
//! edges), which the front ends print as warnings.

use std::collections::BTreeMap;

use nalgebra::Vector3;

use crate::error::{Error, Result};
use crate::mesh::{Component, ComponentKind, Mesh, System, make_panel};

/// The mesh as a binary STL file.
pub fn write_binary(mesh: &Mesh) -> Vec<u8> {
    let mut out = Vec::with_capacity(84 + 50 * mesh.triangles.len());
    let mut header = [0u8; 80];
    let text = b"ahv-geometry binary STL, geometry frame (x aft, y starboard, z up), metres";
    header[..text.len()].copy_from_slice(text);
    out.extend_from_slice(&header);
    out.extend_from_slice(&(mesh.triangles.len() as u32).to_le_bytes());
    for (t, p) in mesh.triangles.iter().zip(&mesh.panels) {
        for c in p.normal.iter() {
            out.extend_from_slice(&(*c as f32).to_le_bytes());
        }
        for &vi in t {
            for c in mesh.vertices[vi].iter() {
                out.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}

fn is_binary(bytes: &[u8]) -> bool {
    if bytes.len() < 84 {
        return false;
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
    n.checked_mul(50).and_then(|x| x.checked_add(84)) == Some(bytes.len())
}

/// What [`read_checked`] accepted with a caveat.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StlReport {
    /// Facets in the file.
    pub facets: usize,
    /// Zero-area facets dropped (no normal, no force).
    pub zero_area_facets: usize,
    /// The welded surface's edges ([`Mesh::edge_report`]): boundary edges > 0 is an open
    /// surface (its panel forces miss the closing faces).
    pub edges: crate::mesh::EdgeReport,
}

impl StlReport {
    /// One sentence per caveat (empty: a closed, consistently wound surface, nothing dropped).
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let e = &self.edges;
        if e.boundary_edges > 0 {
            w.push(format!(
                "open surface: {} boundary edge(s) (edges of one facet only); the forces miss \
                 the faces that would close it",
                e.boundary_edges
            ));
        }
        if e.nonmanifold_edges > 0 {
            w.push(format!(
                "{} non-manifold edge(s) (shared by more than two facets)",
                e.nonmanifold_edges
            ));
        }
        if e.misoriented_edges > 0 {
            w.push(format!(
                "{} misoriented edge(s) (neighbouring facets wound in opposite senses: some \
                 normals point inwards)",
                e.misoriented_edges
            ));
        }
        if self.zero_area_facets > 0 {
            w.push(format!(
                "{} zero-area facet(s) of {} dropped",
                self.zero_area_facets, self.facets
            ));
        }
        w
    }
}

/// Reads a binary or ASCII STL into a one-component mesh.
pub fn read(bytes: &[u8]) -> Result<Mesh> {
    read_checked(bytes).map(|(m, _)| m)
}

/// [`read`], with the report of what was accepted with a caveat.
///
/// # Errors
/// [`Error::Stl`] for a file that is not STL, is cut short, has a non-finite coordinate or
/// no facet with a non-zero area.
pub fn read_checked(bytes: &[u8]) -> Result<(Mesh, StlReport)> {
    let tris: Vec<[[f32; 3]; 3]> = if is_binary(bytes) {
        let n = (bytes.len() - 84) / 50;
        (0..n)
            .map(|k| {
                let base = 84 + 50 * k + 12;
                let f = |o: usize| {
                    let s = base + 4 * o;
                    f32::from_le_bytes([bytes[s], bytes[s + 1], bytes[s + 2], bytes[s + 3]])
                };
                [[f(0), f(1), f(2)], [f(3), f(4), f(5)], [f(6), f(7), f(8)]]
            })
            .collect()
    } else {
        read_ascii(bytes)?
    };
    let mut index: BTreeMap<[u32; 3], usize> = BTreeMap::new();
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut panels = Vec::new();
    for (k, t) in tris.iter().enumerate() {
        let mut ids = [0usize; 3];
        for (slot, v) in ids.iter_mut().zip(t) {
            if v.iter().any(|c| !c.is_finite()) {
                return Err(Error::Stl(format!("triangle {k}: non-finite coordinate")));
            }
            // +0.0 folds −0.0 into 0.0 so both weld.
            let key = [
                (v[0] + 0.0).to_bits(),
                (v[1] + 0.0).to_bits(),
                (v[2] + 0.0).to_bits(),
            ];
            *slot = *index.entry(key).or_insert_with(|| {
                vertices.push(Vector3::new(v[0] as f64, v[1] as f64, v[2] as f64));
                vertices.len() - 1
            });
        }
        if let Some(p) = make_panel(&vertices, ids, 0, 0) {
            triangles.push(ids);
            panels.push(p);
        }
    }
    if panels.is_empty() {
        return Err(Error::Stl("no triangle with a non-zero area".into()));
    }
    let mesh = Mesh {
        panels,
        components: vec![Component {
            name: "mesh".into(),
            system: System::Aerodynamic,
            kind: ComponentKind::Body,
            control: None,
        }],
        patches: Vec::new(),
        vertices,
        triangles,
        section_volume_m3: None,
    };
    let report = StlReport {
        facets: tris.len(),
        zero_area_facets: tris.len() - mesh.triangles.len(),
        edges: mesh.edge_report(),
    };
    Ok((mesh, report))
}

fn read_ascii(bytes: &[u8]) -> Result<Vec<[[f32; 3]; 3]>> {
    let text = std::str::from_utf8(bytes).map_err(|_| {
        Error::Stl(
            "neither a binary STL (size does not match the triangle count) nor UTF-8 ASCII STL"
                .into(),
        )
    })?;
    let mut tok = text.split_whitespace();
    match tok.next() {
        Some(w) if w.eq_ignore_ascii_case("solid") => {}
        _ => return Err(Error::Stl("not an STL file: ASCII STL starts with `solid`, and the size does not match a binary STL".into())),
    }
    let mut tris = Vec::new();
    let mut current: Vec<[f32; 3]> = Vec::new();
    let mut in_facet = false;
    let mut ended = false;
    while let Some(w) = tok.next() {
        if ended {
            // Several solids in one file: each starts with `solid` again.
            if w.eq_ignore_ascii_case("solid") {
                ended = false;
            }
            continue;
        }
        if w.eq_ignore_ascii_case("facet") {
            if in_facet {
                return Err(Error::Stl(format!(
                    "facet {} has no endfacet before the next facet",
                    tris.len()
                )));
            }
            in_facet = true;
        } else if w.eq_ignore_ascii_case("endsolid") {
            if in_facet {
                return Err(Error::Stl(format!(
                    "facet {} has no endfacet before endsolid",
                    tris.len()
                )));
            }
            ended = true;
        } else if w.eq_ignore_ascii_case("vertex") {
            let mut v = [0f32; 3];
            for c in &mut v {
                let s = tok
                    .next()
                    .ok_or_else(|| Error::Stl("truncated vertex line".into()))?;
                *c = s
                    .parse()
                    .map_err(|_| Error::Stl(format!("vertex coordinate {s:?} is not a number")))?;
            }
            current.push(v);
        } else if w.eq_ignore_ascii_case("endfacet") {
            if current.len() != 3 {
                return Err(Error::Stl(format!(
                    "facet {} has {} vertices, expected 3",
                    tris.len(),
                    current.len()
                )));
            }
            tris.push([current[0], current[1], current[2]]);
            current.clear();
            in_facet = false;
        }
    }
    if in_facet || !current.is_empty() {
        return Err(Error::Stl(format!(
            "truncated ASCII STL: facet {} is not finished (no endfacet)",
            tris.len()
        )));
    }
    if !ended {
        return Err(Error::Stl(
            "truncated ASCII STL: no endsolid after the last facet".into(),
        ));
    }
    if tris.is_empty() {
        return Err(Error::Stl("ASCII STL without facets".into()));
    }
    Ok(tris)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Deflections, Vehicle};

    #[test]
    fn binary_round_trip_is_closed() {
        let m = Vehicle::default()
            .with_target_panels(1000)
            .mesh(&Deflections::default());
        let bytes = write_binary(&m);
        assert_eq!(bytes.len(), 84 + 50 * m.triangles.len());
        let r = read(&bytes).unwrap();
        assert_eq!(r.triangles.len(), m.triangles.len());
        assert!(r.edge_report().is_closed_and_consistent());
        // f32 storage: volume to single precision.
        assert!((r.volume_m3() - m.volume_m3()).abs() < 1e-5 * m.volume_m3());
    }

    #[test]
    fn ascii_tetrahedron() {
        let text = "solid t\n\
            facet normal 0 0 -1\n outer loop\n vertex 0 0 0\n vertex 0 1 0\n vertex 1 0 0\n endloop\n endfacet\n\
            facet normal 0 -1 0\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 0 0 1\n endloop\n endfacet\n\
            facet normal -1 0 0\n outer loop\n vertex 0 0 0\n vertex 0 0 1\n vertex 0 1 0\n endloop\n endfacet\n\
            facet normal 1 1 1\n outer loop\n vertex 1 0 0\n vertex 0 1 0\n vertex 0 0 1\n endloop\n endfacet\n\
            endsolid t\n";
        let m = read(text.as_bytes()).unwrap();
        assert_eq!(m.triangles.len(), 4);
        assert!(m.edge_report().is_closed_and_consistent());
        assert!((m.volume_m3() - 1.0 / 6.0).abs() < 1e-12);
        assert!(m.vector_area().norm() < 1e-12);
    }

    const TET: &str = "solid t\n\
        facet normal 0 0 -1\n outer loop\n vertex 0 0 0\n vertex 0 1 0\n vertex 1 0 0\n endloop\n endfacet\n\
        facet normal 0 -1 0\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 0 0 1\n endloop\n endfacet\n\
        facet normal -1 0 0\n outer loop\n vertex 0 0 0\n vertex 0 0 1\n vertex 0 1 0\n endloop\n endfacet\n\
        facet normal 1 1 1\n outer loop\n vertex 1 0 0\n vertex 0 1 0\n vertex 0 0 1\n endloop\n endfacet\n\
        endsolid t\n";

    #[test]
    fn truncated_files_are_errors() {
        // Cut anywhere before `endsolid`: an error, never a smaller mesh.
        let end = TET.find("endsolid").unwrap();
        for cut in (8..end).step_by(7) {
            let e = read(&TET.as_bytes()[..cut]);
            assert!(e.is_err(), "cut at {cut} read as a mesh");
        }
        let e = read(&TET.as_bytes()[..end]).unwrap_err().to_string();
        assert!(e.contains("endsolid"), "{e}");
        // A binary file one byte short is not read as binary, nor as ASCII.
        let m = Vehicle::default()
            .with_target_panels(200)
            .mesh(&Deflections::default());
        let bytes = write_binary(&m);
        assert!(read(&bytes[..bytes.len() - 1]).is_err());
        let nan = TET.replacen("vertex 0 0 0", "vertex nan 0 0", 1);
        let e = read(nan.as_bytes()).unwrap_err().to_string();
        assert!(e.contains("non-finite"), "{e}");
    }

    #[test]
    fn open_surfaces_and_zero_area_facets_are_reported() {
        let (_, r) = read_checked(TET.as_bytes()).unwrap();
        assert!(r.warnings().is_empty(), "{:?}", r.warnings());
        // Drop one face: three boundary edges. Add a zero-area facet: dropped and counted.
        let second = TET.find("facet normal 0 -1 0").unwrap();
        let third = TET.find("facet normal -1 0 0").unwrap();
        let open = format!("{}{}", &TET[..second], &TET[third..]);
        let (_, r) = read_checked(open.as_bytes()).unwrap();
        assert_eq!(r.edges.boundary_edges, 3);
        assert!(
            r.warnings()[0].contains("3 boundary edge"),
            "{:?}",
            r.warnings()
        );
        let degenerate = TET.replacen(
            "endsolid",
            "facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 2 0 0\n endloop\n endfacet\nendsolid",
            1,
        );
        let (m, r) = read_checked(degenerate.as_bytes()).unwrap();
        assert_eq!((r.facets, r.zero_area_facets, m.triangles.len()), (5, 1, 4));
        assert!(
            r.warnings()
                .iter()
                .any(|w| w.contains("1 zero-area facet(s) of 5"))
        );
    }

    #[test]
    fn garbage_is_an_error() {
        assert!(read(b"hello").is_err());
        assert!(read(b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n").is_err());
        assert!(read(&[0u8; 90]).is_err());
    }
}
