//! No import circle between the modules of a crate may appear that is not already known.
//!
//! Each crate's top-level modules (`src/foo.rs` or `src/foo/mod.rs` with its submodules) are the
//! nodes; a file that names `crate::bar` (in a `use` or a path) gives an edge foo → bar. The
//! strongly connected components of more than one module are import circles (Tarjan 1972). The
//! circles that exist today are listed in [`KNOWN`]; the test fails on any circle that is not
//! inside one of them, so a circle can shrink or go but no new one can come. When you break one,
//! shrink its entry (the test also fails on an entry that no longer matches, so the list stays
//! true).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The crates' source roots, relative to the workspace root.
const CRATES: [&str; 9] = [
    "src",
    "crates/gas/src",
    "crates/geometry/src",
    "crates/aero/src",
    "crates/scramjet/src",
    "crates/fit/src",
    "crates/dynamics/src",
    "crates/cli/src",
    "crates/python/src",
];

/// The circles known today, per crate root: each a set of top-level modules. None are left
/// (issue 25 broke the last ones); the list stays so that the test's rule reads as before.
const KNOWN: &[(&str, &[&str])] = &[];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top-level module a file belongs to (`None` for the crate root and `main.rs`).
fn top_module(root: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(root).ok()?;
    let first = rel.components().next()?.as_os_str().to_str()?.to_string();
    let name = first.strip_suffix(".rs").unwrap_or(&first).to_string();
    (name != "lib" && name != "main").then_some(name)
}

/// The modules a source text names as `crate::NAME` (strings included: a conservative
/// over-approximation).
fn referenced(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = text;
    while let Some(i) = rest.find("crate::") {
        let before = rest[..i].chars().next_back();
        rest = &rest[i + "crate::".len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // e.g. `ahv_fit::crate::` cannot occur, but `mycrate::` can
        }
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.insert(name);
        }
    }
    // `use crate::{a, b::c}` groups.
    let mut rest = text;
    while let Some(i) = rest.find("crate::{") {
        rest = &rest[i + "crate::{".len()..];
        let mut depth = 1usize;
        let mut item = String::new();
        let mut at_start = true;
        for c in rest.chars() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                ',' if depth == 1 => {
                    if !item.is_empty() {
                        out.insert(std::mem::take(&mut item));
                    }
                    at_start = true;
                    continue;
                }
                _ => {}
            }
            if depth == 1 && at_start {
                if c.is_alphanumeric() || c == '_' {
                    item.push(c);
                } else if !item.is_empty() {
                    out.insert(std::mem::take(&mut item));
                    at_start = false;
                }
            }
        }
        if !item.is_empty() {
            out.insert(item);
        }
    }
    out
}

/// The text without `//` comments (doc comments included: a doc link is not an import).
fn strip_comments(text: &str) -> String {
    text.lines()
        .map(|l| l.split_once("//").map_or(l, |(code, _)| code))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Strongly connected components of more than one node (Tarjan's algorithm, iterative).
fn circles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<BTreeSet<String>> {
    let nodes: Vec<&String> = graph.keys().collect();
    let index_of: BTreeMap<&String, usize> =
        nodes.iter().enumerate().map(|(i, n)| (*n, i)).collect();
    let adj: Vec<Vec<usize>> = nodes
        .iter()
        .map(|n| {
            graph[*n]
                .iter()
                .filter_map(|m| index_of.get(m).copied())
                .collect()
        })
        .collect();
    let n = nodes.len();
    let (mut index, mut low, mut on_stack) = (vec![usize::MAX; n], vec![0; n], vec![false; n]);
    let (mut stack, mut next, mut out) = (Vec::new(), 0usize, Vec::new());
    for start in 0..n {
        if index[start] != usize::MAX {
            continue;
        }
        let mut work: Vec<(usize, usize)> = vec![(start, 0)];
        while let Some(&mut (v, ref mut edge)) = work.last_mut() {
            if *edge == 0 && index[v] == usize::MAX {
                index[v] = next;
                low[v] = next;
                next += 1;
                stack.push(v);
                on_stack[v] = true;
            }
            if *edge < adj[v].len() {
                let w = adj[v][*edge];
                *edge += 1;
                if index[w] == usize::MAX {
                    work.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
                continue;
            }
            work.pop();
            if let Some(&(parent, _)) = work.last() {
                low[parent] = low[parent].min(low[v]);
            }
            if low[v] == index[v] {
                let mut comp = BTreeSet::new();
                while let Some(w) = stack.pop() {
                    on_stack[w] = false;
                    comp.insert(nodes[w].clone());
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    out.push(comp);
                }
            }
        }
    }
    out
}

fn crate_circles(root: &Path) -> Vec<BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(root, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        if let Some(m) = top_module(root, f) {
            graph.entry(m).or_default();
        }
    }
    for f in &files {
        let Some(m) = top_module(root, f) else {
            continue;
        };
        let text = std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let code = strip_comments(&text);
        let refs: BTreeSet<String> = referenced(&code)
            .into_iter()
            .filter(|r| *r != m && graph.contains_key(r))
            .collect();
        graph.get_mut(&m).expect("node").extend(refs);
    }
    circles(&graph)
}

#[test]
fn no_new_import_circle_inside_a_crate() {
    let ws = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut problems = Vec::new();
    for krate in CRATES {
        let found = crate_circles(&ws.join(krate));
        let known: Vec<BTreeSet<String>> = KNOWN
            .iter()
            .filter(|(k, _)| *k == krate)
            .map(|(_, m)| m.iter().map(|s| s.to_string()).collect())
            .collect();
        for c in &found {
            if !known.iter().any(|k| c.is_subset(k)) {
                problems.push(format!("{krate}: new import circle {c:?}"));
            }
        }
        for k in &known {
            if !found.iter().any(|c| c == k) {
                problems.push(format!(
                    "{krate}: the known circle {k:?} changed or went (found {found:?}): update KNOWN"
                ));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_circle_finder_finds_a_planted_circle() {
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let edge = |g: &mut BTreeMap<String, BTreeSet<String>>, a: &str, b: &str| {
        g.entry(a.into()).or_default().insert(b.into());
        g.entry(b.into()).or_default();
    };
    edge(&mut g, "a", "b");
    edge(&mut g, "b", "c");
    edge(&mut g, "c", "a");
    edge(&mut g, "c", "d");
    edge(&mut g, "d", "e");
    let found = circles(&g);
    assert_eq!(found.len(), 1);
    assert_eq!(
        found[0],
        ["a", "b", "c"].iter().map(|s| s.to_string()).collect()
    );
    let refs = referenced("use crate::{model::X, terms, lstsq::{a, b}};\nlet x = crate::paper::y;");
    assert_eq!(
        refs,
        ["lstsq", "model", "paper", "terms"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    );
}
