//! The pipeline's error: the step that failed and why ([`Step`], [`Cause`], [`Error`]).

/// The steps of the pipeline, as named in errors and in the report's timing table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Step {
    /// Parsing, patching and validating the whole-file configuration.
    Configuration,
    /// The panel mesh and the pressure laws of its components.
    Mesh,
    /// The aerodynamic database (a superposed panel sweep).
    AeroDatabase,
    /// The engine database (a scramjet sweep) or one engine point.
    EngineDatabase,
    /// The twelve fits of Eqs. 2–13.
    Fit,
    /// The 6-DOF vehicle of a model (inertia, reference values).
    Model,
    /// Level trim.
    Trim,
    /// The flight corridor (Eqs. 44–50).
    Corridor,
    /// Linearization about trim.
    Linearization,
    /// Simulation from trim.
    Simulation,
}

impl Step {
    /// The step's name in messages.
    pub fn as_str(self) -> &'static str {
        match self {
            Step::Configuration => "configuration",
            Step::Mesh => "mesh",
            Step::AeroDatabase => "aero database",
            Step::EngineDatabase => "engine database",
            Step::Fit => "fit",
            Step::Model => "model",
            Step::Trim => "trim",
            Step::Corridor => "corridor",
            Step::Linearization => "linearization",
            Step::Simulation => "simulation",
        }
    }
}

impl std::fmt::Display for Step {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What went wrong inside a step.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Cause {
    /// The configuration (or a patch of it) is not valid.
    #[error(transparent)]
    Config(#[from] crate::config::Error),
    /// A configuration patch names a path that does not exist or gives a value of the wrong type.
    #[error("patch {path:?}: {why}")]
    Patch {
        /// The dotted path (`vehicle.wing.span_m`).
        path: String,
        /// Why it does not apply.
        why: String,
    },
    /// A grid axis is empty or not finite.
    #[error("grid axis {axis}: {why}")]
    Grid {
        /// The axis (`mach`, `alpha_deg`, ...).
        axis: &'static str,
        /// What is wrong.
        why: String,
    },
    /// Panel aerodynamics.
    #[error(transparent)]
    Aero(#[from] ahv_aero::Error),
    /// The scramjet model.
    #[error(transparent)]
    Scramjet(#[from] ahv_scramjet::Error),
    /// The fits.
    #[error(transparent)]
    Fit(#[from] ahv_fit::Error),
    /// The 6-DOF model.
    #[error(transparent)]
    Dynamics(#[from] ahv_dynamics::Error),
    /// The step needs the scramjet and the vehicle has none (a component vehicle such as the
    /// winged-cone preset is aero only: configuration, mesh and aero database).
    #[error(
        "this vehicle has no engine (a component vehicle such as winged-cone is aero only: \
         configuration, mesh and aero database)"
    )]
    NoEngine,
    /// A step that starts from trim found none (the trim status says why).
    #[error(
        "no equilibrium to start from at {speed_m_s} m/s, {altitude_km} km: trim status {status}"
    )]
    NoTrim {
        /// Speed \[m/s\].
        speed_m_s: f64,
        /// Altitude \[km\].
        altitude_km: f64,
        /// The trim status word.
        status: &'static str,
    },
}

/// A failed step: which one, and why.
#[derive(Debug, thiserror::Error)]
#[error("step {step}: {cause}")]
pub struct Error {
    /// The step that failed.
    pub step: Step,
    /// Why.
    #[source]
    pub cause: Cause,
}

impl Error {
    pub(super) fn at(step: Step) -> impl FnOnce(Cause) -> Error {
        move |cause| Error { step, cause }
    }

    pub(crate) fn wrap<E: Into<Cause>>(step: Step) -> impl FnOnce(E) -> Error {
        move |e| Error {
            step,
            cause: e.into(),
        }
    }

    /// The step that failed.
    pub fn step(&self) -> Step {
        self.step
    }

    /// Whether the input (configuration, patch, grid, flight point, options) was bad, rather
    /// than a computation failing on good input.
    pub fn is_input(&self) -> bool {
        match &self.cause {
            Cause::Config(_) | Cause::Patch { .. } | Cause::Grid { .. } => true,
            Cause::Aero(e) => e.is_input(),
            Cause::Scramjet(e) => e.is_input(),
            Cause::Fit(e) => e.is_input(),
            Cause::Dynamics(e) => e.is_input(),
            Cause::NoEngine => true,
            Cause::NoTrim { .. } => false,
        }
    }
}

/// Results of the pipeline.
pub type Result<T> = std::result::Result<T, Error>;
