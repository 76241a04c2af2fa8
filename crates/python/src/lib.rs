//! `ahv._ahv`: the pyo3 extension module of the `ahv` wheel. No physics here: wrappers, numpy
//! conversions and the error mapping only; every function calls the Rust crates through the
//! `ahv` facade. One file per area registers its functions.
// pyo3's macros expand to unsafe code; this crate has no unsafe of its own.
#![allow(unsafe_code)]

mod aero;
mod convert;
mod dynamics;
mod engine;
mod errors;
mod export;
mod fit;
mod gas;
mod geometry;
mod reproduce;
mod source;
mod study;
mod thermo;

use pyo3::prelude::*;

/// The extension's Rust allocations go to mimalloc, not to the host process's `malloc`: a Dask
/// nanny starts its workers with `MALLOC_TRIM_THRESHOLD_=65536`, which freezes glibc's mmap
/// threshold at 128 KiB, so every buffer above that (mesh, database and fit arrays) became an
/// mmap/munmap pair with fresh page faults, and a design ran 25-40 % slower on a worker than in
/// this process (`crates/python/benches/dask_overhead.py`, `docs/studies.md`). Memory handed to
/// Python (numpy arrays over Rust vectors) is freed by Rust, so through the same allocator.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// The extension module.
#[pymodule]
fn _ahv(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The front ends' option defaults, from the library's one list (`ahv::request::defaults`).
    let defaults = pyo3::types::PyDict::new(m.py());
    for (name, v) in ahv::request::defaults() {
        defaults.set_item(name, convert::json_to_py(m.py(), &v)?)?;
    }
    m.add("DEFAULTS", defaults)?;
    errors::register(m)?;
    gas::register(m)?;
    thermo::register(m)?;
    geometry::register(m)?;
    fit::register(m)?;
    dynamics::register(m)?;
    aero::register(m)?;
    engine::register(m)?;
    study::register(m)?;
    export::register(m)?;
    reproduce::register(m)?;
    Ok(())
}
