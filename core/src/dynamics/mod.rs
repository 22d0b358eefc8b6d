//! Dynamic equilibrium by mode superposition and Newmark integration (eq. 10-22,
//! method.md §4-6, issue #5).

pub mod arrival;
pub mod contact;
pub mod initial;
pub mod loads;
pub mod mode;
pub mod newmark;
pub mod rigid_path;
pub mod runs;
pub mod stop;

pub use loads::{LoadError, Targets};
pub use newmark::{Newmark, NewmarkError};
pub use stop::{Criteria, Distance, Monitor, Stop};

/// Why the dynamics cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// Invalid Newmark parameters or time step.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// The node pairs cannot drive the morph.
    #[error(transparent)]
    Loads(#[from] LoadError),
    /// A numeric parameter out of its range.
    #[error("{name} = {value} is invalid (give {expected})")]
    Parameter {
        /// The parameter's name, as in the configuration.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is accepted.
        expected: Range,
    },
    /// The morph would record more node states than allowed (docs/limits.md).
    #[error("max_steps = {steps} on {nodes} nodes would record more than the {max} node states allowed (give a smaller max_steps, or shapes with fewer nodes)")]
    TooMuchWork {
        /// The step limit asked for.
        steps: usize,
        /// Nodes of the initial shape.
        nodes: usize,
        /// Largest number of node states ((steps + 1) × nodes) a morph may record.
        max: usize,
    },
    /// The matrices, modes and node lists handed to the integration do not fit together.
    #[error("the integration got {dofs} degrees of freedom, {modes} modes and {nodes} nodes, which do not fit (give a 2m × 2m mass, 2m × n modes with n ≥ 1, and m nodes)")]
    Dimension {
        /// Rows of the mass matrix (2m).
        dofs: usize,
        /// Kept modes n.
        modes: usize,
        /// Nodes m.
        nodes: usize,
    },
    /// The state at t = 0 already holds non-finite numbers.
    #[error("the initial state of the morph is not finite (check the shapes and c_X, c_V, k for huge values)")]
    NonFiniteStart,
    /// The effective matrix of the implicit option could not be factored.
    #[error("the implicit system diag(k̂) + k ΦᵀΦ is not positive definite (check that the modes are finite and the time step positive, or use explicit loads)")]
    NotPositiveDefinite,
}

impl DynamicsError {
    /// [`DynamicsError::Parameter`] unless `value` lies in `expected`.
    pub fn check(name: &'static str, value: f64, expected: Range) -> Result<(), DynamicsError> {
        if expected.contains(value) {
            Ok(())
        } else {
            Err(DynamicsError::Parameter {
                name,
                value,
                expected,
            })
        }
    }
}

use crate::linalg;
use crate::schema::{self, Range};
use nalgebra::{DMatrix, DVector};
use newmark::Motion;

pub use loads::{Loads, Unmatched};
pub use mode::ModalEquation;

/// The model the dynamics integrates, in normalised units (method.md §0-4): mass, the kept
/// band of mass-normalised modes and their damping.
#[derive(Clone, Copy, Debug)]
pub struct System<'a> {
    /// Mass matrix M (2m × 2m, eq. 14, method.md §1).
    pub mass: &'a DMatrix<f64>,
    /// The kept modes Φ (2m × n, columns mass-normalised: Φᵀ M Φ = I, eq. 14), lowest first.
    pub modes: &'a DMatrix<f64>,
    /// ω² of each kept mode (eq. 14).
    pub omega2: &'a [f64],
    /// Modal damping coefficient α̂ + β̂ ω² of each kept mode (eq. 5, 13, method.md §2).
    pub damping: &'a [f64],
    /// β̂ of C = α̂ M + β̂ K (eq. 5), which also damps the attraction (see [`Integration`]).
    pub stiffness_damping: f64,
}

impl System<'_> {
    /// μ̄, the mean diagonal entry of M: the consistent loads' M̂ = M / μ̄ (method.md §5).
    pub fn mean_mass(&self) -> f64 {
        self.mass.diagonal().mean()
    }
}

/// The integration settings (method.md §4-5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Global stiffness constant k of the loads (eq. 20-21), ≥ 0.
    pub k: f64,
    /// Time step Δt (> 0).
    pub dt: f64,
    /// Newmark's α and δ (eq. 15-17).
    pub newmark: Newmark,
    /// c_X of the initial displacement U⁰ = c_X (T − X₁) (eq. 18, 22).
    pub cx: f64,
    /// c_V of the initial velocity Ẋ⁰ = c_V X⁰ (eq. 19).
    pub cv: f64,
    /// Treat the attraction implicitly (R^{t+Δt}) instead of the paper's R^t (see
    /// [`Integration`]).
    pub implicit_loads: bool,
    /// How the attraction becomes nodal forces (method.md §5).
    pub loads: Loads,
    /// Self-contact ([`contact`]), or none. Acts with consistent loads.
    pub contact: Option<ContactSettings>,
}

/// What the self-contact needs to know of the shape ([`contact`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSettings {
    /// The barrier's reach d̂ (normalised units, [`contact::reach`]).
    pub reach: f64,
    /// Whether the contour is closed.
    pub closed: bool,
}

/// Mode superposition integrated by Newmark (eq. 12-16), stepping the modal coordinates of
/// the kept modes and giving back the nodal displacement U = Φ X and the loads.
///
/// The equation integrated is
///
/// ```text
/// M Ü + (α̂ M + β̂ (K + k W)) U̇ + K U = R,   R = k W (T − X₁ − U)   (eq. 10, 20-21)
/// ```
///
/// with W = M̂ = M / μ̄ for [`Loads::Consistent`] (the attraction read as a body force
/// interpolated like the displacement, μ̄ the mean diagonal of M so that k keeps its meaning)
/// and W = I for [`Loads::Nodal`] (the paper's literal nodal forces). Every node has a target
/// (method.md §5). Beyond the paper, the attraction is damped by the same
/// stiffness-proportional Rayleigh term as the structure (β̂ k W): without it the motion of
/// the shape towards its target, the rigid modes on the attraction's spring, has only α̂,
/// which the narrow Gaussian spectrum drives to about 0 (see `fem::damping`'s fit), and the
/// shape would swing about its target for ever.
///
/// *Consistent loads.* Φᵀ M̂ Φ = I / μ̄, so the modal load is κ (g − X) with κ = k / μ̄ and
/// g = Φᵀ M (T − X₁): every mode is its own oscillator pulled towards its own target, and the
/// paper's Newmark applies to each exactly ([`ModalEquation`]), explicit (R^t, eq. 16; stable
/// while κΔt² < 4) or implicit (unconditionally stable). A step costs O(n) plus the
/// reconstruction U = Φ X.
///
/// *Nodal loads.* The modal load is k Φᵀ (T − X₁ − Φ X), which couples the modes through
/// k ΦᵀΦ. Explicitly (the paper's eq. 16) the displacement at t + Δt is solved with the load of
/// the current state, and the step is completed by the equation of motion at t + Δt with the
/// load of the new shape (the velocity-Verlet completion of [`ModalEquation`]'s explicit
/// step, applied to the coupled load): stable while κΔt² < 4 for the modal stiffness κ of the
/// attraction (up to k / λ_min(M)). Implicitly the effective matrix
/// diag(k̂_j) + k (1 + β̂ δ/(αΔt)) ΦᵀΦ is factored once (Cholesky, n × n) and reused.
#[derive(Clone, Debug)]
pub struct Integration<'a> {
    system: System<'a>,
    step: newmark::Step,
    k: f64,
    /// T − X₁: the displacement that brings every node onto its target.
    pull: DVector<f64>,
    kind: Kind,
    implicit_loads: bool,
    /// In the settling phase ([`arrival`]).
    settling: bool,
    /// X₁, the initial nodes (stacked), and the self-contact, for the contact forces.
    initial: DVector<f64>,
    contact: Option<ContactSettings>,
    /// Whether the current outline is simple (the self-contact keeps it so, [`contact`]).
    simple: bool,
    time: f64,
    dt: f64,
    displacement: DVector<f64>,
    loads: DVector<f64>,
}

/// The modal equations: uncoupled (consistent loads) or coupled by k ΦᵀΦ (nodal loads).
#[derive(Clone, Debug)]
enum Kind {
    Uncoupled(Vec<ModalEquation>),
    Coupled(Coupled),
}

/// The nodal loads' coupled modal equations.
#[derive(Clone, Debug)]
struct Coupled {
    keff: Vec<f64>,
    implicit: Option<Implicit>,
    motion: Vec<Motion>,
    /// The modal load felt at t: Φᵀ (R^t − β̂ k U̇^t).
    force: DVector<f64>,
}

/// The implicit option's factored effective system, its constant load k Φᵀ (T − X₁) and
/// the attraction's damping matrix β̂ k ΦᵀΦ.
#[derive(Clone, Debug)]
struct Implicit {
    factor: nalgebra::Cholesky<f64, nalgebra::Dyn>,
    force: DVector<f64>,
    damping: DMatrix<f64>,
}

impl<'a> Integration<'a> {
    /// Sets up the integration at t = 0 (eq. 18-19, 22): `initial` are the stacked nodes X₁
    /// of the initial shape and `targets` the stacked target points T (both in the model's
    /// normalised frame); `matched[i]` tells whether node i has a partner.
    pub fn start(
        system: System<'a>,
        settings: &Settings,
        initial: &DVector<f64>,
        targets: &DVector<f64>,
        matched: &[bool],
    ) -> Result<Integration<'a>, DynamicsError> {
        let dofs = system.mass.nrows();
        let n = system.modes.ncols();
        let fits = system.mass.ncols() == dofs
            && system.modes.nrows() == dofs
            && system.omega2.len() == n
            && system.damping.len() == n
            && initial.len() == dofs
            && targets.len() == dofs
            && 2 * matched.len() == dofs;
        if !fits || n == 0 {
            return Err(DynamicsError::Dimension {
                dofs,
                modes: n,
                nodes: matched.len(),
            });
        }
        let check = |p: schema::Parameter, v: f64| DynamicsError::check(p.name, v, p.range());
        check(schema::K, settings.k)?;
        check(schema::CX, settings.cx)?;
        check(schema::CV, settings.cv)?;
        let step = settings.newmark.step(settings.dt)?;
        let pull = targets - initial;
        let beta = system.stiffness_damping;
        DynamicsError::check("stiffness_damping", beta, Range::NON_NEGATIVE)?;

        let u0 = initial::displacement(settings.cx, settings.k, targets, initial, matched);
        let (x0, v0) = initial::modal(system.modes, system.mass, &u0, settings.cv);
        let kind = match settings.loads {
            Loads::Consistent => {
                let kappa = settings.k / system.mean_mass();
                let goal = system.modes.tr_mul(&(system.mass * &pull));
                Kind::Uncoupled(
                    (0..n)
                        .map(|j| {
                            ModalEquation::start(
                                system.damping[j],
                                system.omega2[j],
                                kappa,
                                beta * kappa,
                                goal[j],
                                x0[j],
                                v0[j],
                            )
                        })
                        .collect(),
                )
            }
            Loads::Nodal => {
                Kind::Coupled(Coupled::start(&system, settings, &step, &pull, &x0, &v0)?)
            }
        };
        let displacement = linalg::apply(system.modes, &x0);
        let loads = loads::attraction(settings.k, &pull, &displacement);
        let mut integration = Integration {
            system,
            step,
            k: settings.k,
            pull,
            kind,
            implicit_loads: settings.implicit_loads,
            settling: false,
            initial: initial.clone(),
            contact: settings.contact,
            simple: false,
            time: 0.0,
            dt: settings.dt,
            displacement,
            loads,
        };
        integration.simple = integration.outline_simple(&integration.displacement);
        Ok(integration)
    }

    /// Whether the outline X₁ + U is simple (always false without self-contact, which is the
    /// only one to ask).
    fn outline_simple(&self, u: &DVector<f64>) -> bool {
        self.contact.is_some_and(|c| {
            !crate::geometry::polyline_self_intersects(
                &crate::geometry::unstack(&(&self.initial + u)),
                c.closed,
            )
        })
    }

    /// Current time t.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Current nodal displacement U^t = Φ X^t (normalised units, layout [u..., v...]).
    pub fn displacement(&self) -> &DVector<f64> {
        &self.displacement
    }

    /// The attraction's nodal intensity k (T − X₁ − U^t) (the "charges" of eq. 20-21;
    /// normalised force per unit mass density with consistent loads, normalised force with
    /// nodal ones; layout [u..., v...]).
    pub fn loads(&self) -> &DVector<f64> {
        &self.loads
    }

    /// Current modal coordinates X^t.
    pub fn modal_displacement(&self) -> DVector<f64> {
        match &self.kind {
            Kind::Uncoupled(eqs) => {
                DVector::from_iterator(eqs.len(), eqs.iter().map(|e| e.motion.x))
            }
            Kind::Coupled(c) => {
                DVector::from_iterator(c.motion.len(), c.motion.iter().map(|m| m.x))
            }
        }
    }

    /// The attraction's current k (the loads' stiffness constant, raised while settling,
    /// [`arrival`]).
    pub fn k(&self) -> f64 {
        self.k
    }

    /// The attraction's spring κ = k / μ̄ as the modes feel it with consistent loads (the
    /// current one, raised while settling).
    pub fn spring(&self) -> f64 {
        self.k / self.system.mean_mass()
    }

    /// Whether the self-contact acts.
    pub fn has_contact(&self) -> bool {
        self.contact.is_some()
    }

    /// Ends the self-contact from the next step on ([`contact`]: when it holds the shape
    /// short of its target, arriving comes first).
    pub fn release_contact(&mut self) {
        self.contact = None;
    }

    /// Begins the settling phase ([`arrival`]): from the next step on, the attraction is
    /// raised and critically damped, and treated implicitly. Only the uncoupled equations of
    /// consistent loads settle; with nodal loads this returns false and changes nothing.
    pub fn begin_settling(&mut self) -> bool {
        if !matches!(self.kind, Kind::Uncoupled(_)) {
            return false;
        }
        self.settling = true;
        self.implicit_loads = true;
        true
    }

    /// Advances one time step Δt (eq. 16), explicitly or implicitly in the loads.
    pub fn advance(&mut self) {
        let modes = self.system.modes;
        let next = match &mut self.kind {
            Kind::Uncoupled(eqs) => {
                if self.settling {
                    let (cap, beta) = (arrival::cap(self.dt), self.system.stiffness_damping);
                    for e in eqs.iter_mut() {
                        e.stiffen_critically(arrival::GROWTH, cap, beta);
                    }
                    if let Some(e) = eqs.first() {
                        self.k = e.spring * self.system.mean_mass();
                    }
                }
                let before: Vec<Motion> = eqs.iter().map(|e| e.motion).collect();
                for e in eqs.iter_mut() {
                    e.advance(&self.step, self.dt, self.implicit_loads);
                }
                if let (Some(c), true) = (self.contact, self.simple) {
                    // The self-contact, implicit: the step's end minimises the incremental
                    // potential ([`contact::Incremental`]), and each mode is stepped again
                    // from its start with the load that puts it there.
                    let stiffness: Vec<f64> = eqs
                        .iter()
                        .map(|e| e.stiffness(&self.step, self.implicit_loads))
                        .collect();
                    let free = DVector::from_iterator(eqs.len(), eqs.iter().map(|e| e.motion.x));
                    let start = DVector::from_iterator(eqs.len(), before.iter().map(|b| b.x));
                    let end = contact::Incremental {
                        modes,
                        initial: &self.initial,
                        stiffness: &stiffness,
                        free: &free,
                        kappa: self.k / self.system.mean_mass(),
                        reach: c.reach,
                        closed: c.closed,
                    }
                    .minimise(&start);
                    if end != free {
                        for (j, (e, b)) in eqs.iter_mut().zip(&before).enumerate() {
                            e.motion = *b;
                            let load = stiffness[j] * (end[j] - free[j]);
                            e.advance_with(&self.step, self.dt, self.implicit_loads, load);
                        }
                    }
                }
                DVector::from_iterator(eqs.len(), eqs.iter().map(|e| e.motion.x))
            }
            Kind::Coupled(c) => c.advance(&self.system, &self.step, self.k, self.dt, &self.pull),
        };
        self.displacement = linalg::apply(modes, &next);
        self.loads = loads::attraction(self.k, &self.pull, &self.displacement);
        // A contact step from a simple outline ends simple by construction
        // (contact::Incremental); only an outline not yet simple needs the test again.
        if self.contact.is_some() && !self.simple {
            self.simple = self.outline_simple(&self.displacement);
        }
        self.time += self.dt;
    }
}

impl Coupled {
    fn start(
        system: &System<'_>,
        settings: &Settings,
        step: &newmark::Step,
        pull: &DVector<f64>,
        x0: &DVector<f64>,
        v0: &DVector<f64>,
    ) -> Result<Coupled, DynamicsError> {
        let n = system.modes.ncols();
        let beta = system.stiffness_damping;
        let keff: Vec<f64> = (0..n)
            .map(|j| step.effective_stiffness(system.damping[j], system.omega2[j]))
            .collect();
        let implicit = if settings.implicit_loads {
            let phi = system.modes;
            let coupling = phi.tr_mul(phi) * settings.k;
            let mut s = &coupling * (1.0 + beta * step.damping_weight());
            for (j, kj) in keff.iter().enumerate() {
                s[(j, j)] += kj;
            }
            let factor = s.cholesky().ok_or(DynamicsError::NotPositiveDefinite)?;
            Some(Implicit {
                factor,
                force: phi.tr_mul(pull) * settings.k,
                damping: coupling * beta,
            })
        } else {
            None
        };
        let displacement = linalg::apply(system.modes, x0);
        let loads = loads::attraction(settings.k, pull, &displacement);
        // The modal load felt at t = 0: the attraction and its damping β̂ k U̇⁰.
        let force = match &implicit {
            Some(imp) => system.modes.tr_mul(&loads) - &imp.damping * v0,
            None => {
                let dashpot = system.modes * v0 * (beta * settings.k);
                system.modes.tr_mul(&(&loads - dashpot))
            }
        };
        let a0 = initial::acceleration(&force, system.damping, system.omega2, x0, v0);
        let motion = (0..n)
            .map(|j| Motion {
                x: x0[j],
                v: v0[j],
                a: a0[j],
            })
            .collect();
        Ok(Coupled {
            keff,
            implicit,
            motion,
            force,
        })
    }

    /// One step of the coupled modal equations; returns the modal displacement at t + Δt.
    fn advance(
        &mut self,
        system: &System<'_>,
        step: &newmark::Step,
        k: f64,
        dt: f64,
        pull: &DVector<f64>,
    ) -> DVector<f64> {
        let System {
            modes,
            damping,
            omega2,
            ..
        } = *system;
        let history: Vec<f64> = (0..self.motion.len())
            .map(|j| step.history(damping[j], self.motion[j]))
            .collect();
        match &self.implicit {
            Some(imp) => {
                let coupled = DVector::from_iterator(
                    history.len(),
                    self.motion.iter().map(|&m| step.damping_history(m)),
                );
                let rhs = &imp.force + DVector::from_vec(history) + &imp.damping * coupled;
                let next = imp.factor.solve(&rhs);
                for (j, m) in self.motion.iter_mut().enumerate() {
                    *m = step.complete(*m, next[j]);
                }
                next
            }
            None => {
                let next: DVector<f64> = DVector::from_iterator(
                    history.len(),
                    (0..history.len()).map(|j| (self.force[j] + history[j]) / self.keff[j]),
                );
                let loads = loads::attraction(k, pull, &linalg::apply(modes, &next));
                // The attraction's damping −β̂ k U̇ at t + Δt, from the velocity predicted
                // with the acceleration at t (the new acceleration is not known yet).
                let predicted = DVector::from_iterator(
                    self.motion.len(),
                    self.motion.iter().map(|m| m.v + dt * m.a),
                );
                let dashpot = modes * predicted * (system.stiffness_damping * k);
                self.force = modes.tr_mul(&(&loads - dashpot));
                for (j, m) in self.motion.iter_mut().enumerate() {
                    *m = step.complete_in_equilibrium(
                        damping[j],
                        omega2[j],
                        *m,
                        next[j],
                        self.force[j],
                    );
                }
                next
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 4-node toy model: SPD mass and stiffness with their mass-normalised modes.
    struct Toy {
        mass: DMatrix<f64>,
        stiffness: DMatrix<f64>,
        modes: DMatrix<f64>,
        omega2: Vec<f64>,
        damping: Vec<f64>,
        rayleigh: (f64, f64),
    }

    fn toy() -> Toy {
        let n = 8;
        let b = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 5) as f64 * 0.3);
        let mass = &b * b.transpose() + DMatrix::identity(n, n) * 2.0;
        let c = DMatrix::from_fn(n, n, |i, j| ((i * 5 + j * 11) % 7) as f64 * 0.2 - 0.5);
        let stiffness = &c * c.transpose() + DMatrix::identity(n, n) * 0.1;
        let l = mass.clone().cholesky().unwrap().l();
        let linv = l.try_inverse().unwrap();
        let eig = (&linv * &stiffness * linv.transpose()).symmetric_eigen();
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let phi_all = linv.transpose() * &eig.eigenvectors;
        let modes = DMatrix::from_fn(n, n, |i, j| phi_all[(i, order[j])]);
        let omega2: Vec<f64> = order.iter().map(|&j| eig.eigenvalues[j]).collect();
        let rayleigh = (0.05, 0.02);
        let damping = omega2.iter().map(|w| rayleigh.0 + rayleigh.1 * w).collect();
        Toy {
            mass,
            stiffness,
            modes,
            omega2,
            damping,
            rayleigh,
        }
    }

    impl Toy {
        fn system(&self) -> System<'_> {
            System {
                mass: &self.mass,
                modes: &self.modes,
                omega2: &self.omega2,
                damping: &self.damping,
                stiffness_damping: self.rayleigh.1,
            }
        }
    }

    fn settings(k: f64, implicit_loads: bool) -> Settings {
        Settings {
            k,
            dt: 1.0,
            newmark: Newmark::average_acceleration(),
            cx: 0.2,
            cv: 0.1,
            implicit_loads,
            loads: Loads::Nodal,
            contact: None,
        }
    }

    fn shapes() -> (DVector<f64>, DVector<f64>, Vec<bool>) {
        let initial = DVector::from_vec(vec![1.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, -1.0]);
        let targets = DVector::from_vec(vec![1.5, 0.2, -1.2, 0.1, 0.3, 1.4, -0.2, -0.8]);
        (initial, targets, vec![true, true, false, true])
    }

    #[test]
    fn all_modes_reproduce_newmark_on_the_nodal_system() {
        // With every mode kept and Rayleigh damping, mode superposition is exact: the same
        // explicit-load scheme on M Ü + (C + β̂ k I) U̇ + K U = R (displacement from the load
        // at t, completion in equilibrium with the load at t + Δt) gives the same U.
        let toy = toy();
        let s = settings(0.5, false);
        let (x1, t, matched) = shapes();
        let mut sim = Integration::start(toy.system(), &s, &x1, &t, &matched).unwrap();
        let c = &toy.mass * toy.rayleigh.0 + &toy.stiffness * toy.rayleigh.1;
        let (al, de, dt) = (0.25, 0.5, 1.0);
        let a = [
            1.0 / (al * dt * dt),
            de / (al * dt),
            1.0 / (al * dt),
            1.0 / (2.0 * al) - 1.0,
            de / al - 1.0,
            dt / 2.0 * (de / al - 2.0),
            dt * (1.0 - de),
            de * dt,
        ];
        let kh = &toy.mass * a[0] + &c * a[1] + &toy.stiffness;
        let kh = kh.lu();
        let mut u = sim.displacement().clone();
        let x0 = sim.modal_displacement();
        let mut v = &toy.modes * (&x0 * s.cv);
        let pull = &t - &x1;
        let dashpot = toy.rayleigh.1 * s.k;
        let mut felt = (&pull - &u) * s.k - &v * dashpot;
        let mut acc = toy
            .mass
            .clone()
            .lu()
            .solve(&(&felt - &c * &v - &toy.stiffness * &u))
            .unwrap();
        // Completion in equilibrium: (M + δΔt C) Ü' = R' − C (U̇ + (1 − δ)Δt Ü) − K U'.
        let completion = (&toy.mass + &c * a[7]).lu();
        for _ in 0..30 {
            let rhs = &felt
                + &toy.mass * (&u * a[0] + &v * a[2] + &acc * a[3])
                + &c * (&u * a[1] + &v * a[4] + &acc * a[5]);
            let un = kh.solve(&rhs).unwrap();
            // The attraction's damping from the velocity predicted with the old acceleration.
            felt = (&pull - &un) * s.k - (&v + &acc * dt) * dashpot;
            let v_known = &v + &acc * a[6];
            let an = completion
                .solve(&(&felt - &c * &v_known - &toy.stiffness * &un))
                .unwrap();
            v = v_known + &an * a[7];
            u = un;
            acc = an;
            sim.advance();
        }
        // Two routes through 30 steps of well-conditioned 8 × 8 solves: rounding only.
        assert!((sim.displacement() - &u).norm() < 1e-9 * u.norm());
        assert_eq!(sim.time(), 30.0);
    }

    /// The static equilibrium K U + k U = k (T − X₁) that a damped morph settles into.
    fn equilibrium(toy: &Toy, k: f64) -> DVector<f64> {
        let (x1, t, _) = shapes();
        let n = toy.stiffness.nrows();
        (&toy.stiffness + DMatrix::identity(n, n) * k)
            .lu()
            .solve(&((t - x1) * k))
            .unwrap()
    }

    #[test]
    fn small_k_settles_on_the_static_equilibrium_either_way() {
        let toy = toy();
        let (x1, t, matched) = shapes();
        // Explicit loads are stable while κΔt² < 4 for the stiffest attraction direction,
        // κ = k / λ_min(M); k = λ_min(M) keeps κΔt² = 1.
        let k = toy.mass.symmetric_eigenvalues().min();
        for implicit in [false, true] {
            let mut sim =
                Integration::start(toy.system(), &settings(k, implicit), &x1, &t, &matched)
                    .unwrap();
            for _ in 0..5000 {
                sim.advance();
            }
            let want = equilibrium(&toy, k);
            // Every direction is damped by Rayleigh damping of at least 0.05 (e^{-0.025 t}),
            // so after 5000 steps the transients are far below 1e-8.
            let err = (sim.displacement() - &want).norm();
            assert!(err < 1e-8, "implicit {implicit}: {err}");
            assert!((sim.loads() - (&t - &x1 - &want) * k).norm() < 1e-8);
        }
    }

    #[test]
    fn large_k_diverges_explicitly_and_settles_implicitly() {
        let toy = toy();
        let (x1, t, matched) = shapes();
        let k = 200.0;
        let mut explicit =
            Integration::start(toy.system(), &settings(k, false), &x1, &t, &matched).unwrap();
        for _ in 0..60 {
            explicit.advance();
        }
        assert!(explicit.displacement().norm() > 1e6);

        // Implicitly, with the attraction damped like the structure (β̂ k I), the same k
        // settles on the static equilibrium; the swing at ω ≈ √(k/λ(M)) ≈ 3-10 has
        // ξ = β̂ω/2 ≥ 0.03, gone to far below 1e-8 within 3000 steps.
        let want = equilibrium(&toy, k);
        let mut implicit =
            Integration::start(toy.system(), &settings(k, true), &x1, &t, &matched).unwrap();
        for _ in 0..3000 {
            implicit.advance();
        }
        let err = (implicit.displacement() - &want).norm();
        assert!(err < 1e-8, "{err}");
    }

    #[test]
    fn implicit_loads_reproduce_newmark_with_the_attraction_in_k_and_c() {
        // Implicit loads = Newmark on M Ü + (C + β̂ k I) U̇ + (K + k I) U = k (T − X₁): the
        // nodal system integrated directly must give the same U.
        let toy = toy();
        let k = 3.0;
        let (x1, t, matched) = shapes();
        let s = settings(k, true);
        let mut sim = Integration::start(toy.system(), &s, &x1, &t, &matched).unwrap();
        let n = toy.mass.nrows();
        let id = DMatrix::<f64>::identity(n, n);
        let (ra, rb) = toy.rayleigh;
        let c = &toy.mass * ra + (&toy.stiffness + &id * k) * rb;
        let kk = &toy.stiffness + &id * k;
        let (al, de, dt) = (0.25, 0.5, 1.0);
        let (a0, a1, a2, a3) = (
            1.0 / (al * dt * dt),
            de / (al * dt),
            1.0 / (al * dt),
            1.0 / (2.0 * al) - 1.0,
        );
        let (a4, a5, a6, a7) = (
            de / al - 1.0,
            dt / 2.0 * (de / al - 2.0),
            dt * (1.0 - de),
            de * dt,
        );
        let kh = (&toy.mass * a0 + &c * a1 + &kk).lu();
        let f = (&t - &x1) * k;
        let mut u = sim.displacement().clone();
        let mut v = &toy.modes * (sim.modal_displacement() * s.cv);
        let mut acc = toy
            .mass
            .clone()
            .lu()
            .solve(&(&f - &c * &v - &kk * &u))
            .unwrap();
        for _ in 0..25 {
            let rhs = &f
                + &toy.mass * (&u * a0 + &v * a2 + &acc * a3)
                + &c * (&u * a1 + &v * a4 + &acc * a5);
            let un = kh.solve(&rhs).unwrap();
            let an = (&un - &u) * a0 - &v * a2 - &acc * a3;
            v = &v + &acc * a6 + &an * a7;
            u = un;
            acc = an;
            sim.advance();
        }
        // Rounding of two routes through 25 well-conditioned 8 × 8 solves.
        assert!((sim.displacement() - &u).norm() < 1e-9 * u.norm());
    }

    #[test]
    fn invalid_settings_are_refused() {
        let toy = toy();
        let (x1, t, matched) = shapes();
        let bad_k = settings(-1.0, false);
        let err = Integration::start(toy.system(), &bad_k, &x1, &t, &matched).unwrap_err();
        assert!(err.to_string().starts_with("k = -1 is invalid"), "{err}");
        let bad_dt = Settings {
            dt: 0.0,
            ..settings(1.0, false)
        };
        assert!(matches!(
            Integration::start(toy.system(), &bad_dt, &x1, &t, &matched),
            Err(DynamicsError::Newmark(NewmarkError::TimeStep(_)))
        ));
        assert!(matches!(
            Integration::start(toy.system(), &settings(1.0, false), &x1, &t, &matched[..3]),
            Err(DynamicsError::Dimension { .. })
        ));
    }
}
