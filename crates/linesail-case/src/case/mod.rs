//! A case: everything one deployment run needs, as plain data read from a RON file.
//!
//! Every field name carries its unit. Every field has a default (the F-111 estimates of
//! MODEL.md section 9), so a case file need only name what it changes; `linesail case`
//! prints the resolved case with every default filled in.

mod builtin;
pub mod link;
mod parse;
mod set;
mod validate;

mod named;
pub use builtin::{builtin, builtin_names, BuiltinCase, BUILTIN};
pub use parse::{from_ron, to_json, to_ron};
pub use set::{
    changes, leaf_paths, real_at, set_path, title, with_overrides, Slider, SLIDERS, SLIDER_PATHS,
};
pub use validate::{
    allowed, limit, validate, Limit, Range, LIMITS, MAX_LINES, MAX_NODES, MAX_TIES,
};

use named::named_option;
use serde::{Deserialize, Serialize};

/// Tie positions within this distance of a node count as on it, ft.
pub const ON_NODE_FT: f64 = 1e-9;

/// One deployment case. Sections follow the physical system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Case {
    /// Short name shown in reports and on screen.
    pub name: String,
    /// Where the numbers come from (free text).
    pub notes: String,
    /// Flight condition at release.
    pub flight: Flight,
    /// The store (node 0).
    pub forebody: Forebody,
    /// Suspension lines.
    pub lines: Lines,
    /// Canopy.
    pub canopy: Canopy,
    /// Deployment bag.
    pub bag: Bag,
    /// Pilot parachute.
    pub pilot: Pilot,
    /// Line ties.
    pub ties: Ties,
    /// Aerodynamic laws and switches.
    pub aero: Aero,
    /// Time stepping and recording.
    pub solver: Solver,
    /// How loads are reported: the snatch windows and the telemetry filter.
    pub loads: Loads,
}

impl Default for Case {
    fn default() -> Self {
        Self {
            name: "unnamed".into(),
            notes: String::new(),
            flight: Flight::default(),
            forebody: Forebody::default(),
            lines: Lines::default(),
            canopy: Canopy::default(),
            bag: Bag::default(),
            pilot: Pilot::default(),
            ties: Ties::default(),
            aero: Aero::default(),
            solver: Solver::default(),
            loads: Loads::default(),
        }
    }
}

/// The flight condition at release.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Flight {
    /// Forebody speed as a Mach number at the release altitude. Default 1.28.
    pub mach: f64,
    /// Angle of attack of the forebody axis, deg; the bag is ejected aft along that axis.
    /// Default 20.
    pub aoa_deg: f64,
    /// Geometric altitude, ft (US 1976 atmosphere). Default 5000.
    pub altitude_ft: f64,
    /// Gravity on every body (g0 = 32.174 ft/s^2, down -y). Default true.
    pub gravity: bool,
}

impl Default for Flight {
    fn default() -> Self {
        Self {
            mach: 1.28,
            aoa_deg: 20.0,
            altitude_ft: 5000.0,
            gravity: true,
        }
    }
}

/// The store the lines are attached to (node 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Forebody {
    /// Weight, lb. Default 2400.
    pub weight_lb: f64,
    /// Drag area, ft^2. Default 0.7.
    pub cds_ft2: f64,
    /// Held fixed at the origin (a ground test stand); then its speed is zero. Default false.
    pub fixed: bool,
    /// Length forward of the attach point, ft: drawing only. Default 12.
    pub length_ft: f64,
    /// Diameter, ft: drawing only. Default 1.5.
    pub diameter_ft: f64,
}

impl Default for Forebody {
    fn default() -> Self {
        Self {
            weight_lb: 2400.0,
            cds_ft2: 0.7,
            fixed: false,
            length_ft: 12.0,
            diameter_ft: 1.5,
        }
    }
}

/// The suspension lines, all N of them moving as one bundle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Lines {
    /// Number of lines N. Default 48.
    pub count: u32,
    /// Length from the attach point to the skirt, ft. Default 50.
    pub length_ft: f64,
    /// Number of line segments (and line nodes) n_L. Default 30 (the paper's).
    pub nodes: u32,
    /// Rated strength of one line, lb. Default 4000.
    pub rated_strength_lb: f64,
    /// Elongation at the rated strength, as a fraction (0.05 = 5 %). Default 0.05.
    pub break_strain: f64,
    /// Weight of one line per foot, lb/ft. Default 0.0064.
    pub weight_lb_per_ft: f64,
    /// Width of one (flat) line, ft. Default 0.0625.
    pub width_ft: f64,
    /// Bag friction while a line segment pays out, lb. Default 0 (the paper's).
    pub bag_friction_lb: f64,
    /// Bending stiffness EI of the whole line bundle, lb ft^2 (MoorDyn's joint form,
    /// MODEL.md section 3). Default 0 (the paper has none).
    pub bending_stiffness_lb_ft2: f64,
    /// Hourglass damping of the lines' odd-even (zigzag) mode, as a fraction of that mode's
    /// critical damping (MODEL.md section 3): across each deployed line segment j a pair of
    /// equal and opposite forces c_j n (n . (v_(j+1) - v_j)), n the segment's normal and
    /// c_j = this times sqrt(T_j lambda), the zigzag's critical damping at the segment's
    /// tension (lb s/ft; none on a slack segment). On a straight chain it is c_h times the
    /// normal part of v_(j-1) - 2 v_j + v_(j+1): it opposes the zigzag and vanishes for a
    /// smooth motion, and momentum is kept. Default 0 (the paper has none).
    pub hourglass_damping: f64,
    /// Damping of the chain's odd-even (zigzag) mode on the line nodes, as a fraction of
    /// that mode's critical damping (docs/model/zigzag.md): at each line node i whose two
    /// neighbours are line nodes, d_i = v_i - (v_(i-1) + v_(i+1)) / 2 taken normal to the
    /// centred tangent x_(i+1) - x_(i-1); node i gets -c_i d_i and each neighbour
    /// +c_i d_i / 2, with c_i = this times sqrt(T_i lambda) and T_i the mean tension of the
    /// node's two segments (lb s/ft; none where both are slack). d_i is zero for any
    /// velocity linear along the chain (translation, rigid rotation, uniform stretching),
    /// so a smooth motion feels it only at O(h^2), and momentum is kept exactly. Default 0.
    pub zigzag_damping: f64,
    /// How far a line node must lie past the bag, along the chord, for the run to count as
    /// line sail, ft. Default `None`: s_L / 30, the paper's segment at its 30 line nodes, so
    /// the flag does not shrink as nodes are added (1.67 ft for F-111).
    pub line_sail_threshold_ft: Option<f64>,
}

impl Default for Lines {
    fn default() -> Self {
        Self {
            count: 48,
            length_ft: 50.0,
            nodes: 30,
            rated_strength_lb: 4000.0,
            break_strain: 0.05,
            weight_lb_per_ft: 0.0064,
            width_ft: 0.0625,
            bag_friction_lb: 0.0,
            bending_stiffness_lb_ft2: 0.0,
            hourglass_damping: 0.0,
            zigzag_damping: 0.0,
            line_sail_threshold_ft: None,
        }
    }
}

/// The canopy, deployed skirt first, as one strip from skirt to vent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Canopy {
    /// Length from skirt to vent along a gore, ft. Default 23.
    pub length_ft: f64,
    /// Number of canopy segments n_C. Default 20 (the paper's).
    pub nodes: u32,
    /// Weight, lb. Default 200.
    pub weight_lb: f64,
    /// Total strength (all gores together), lb. Default 144000.
    pub total_strength_lb: f64,
    /// Elongation at the total strength, as a fraction. Default 0.05.
    pub break_strain: f64,
    /// Width of the folded canopy bundle seen by the cross flow, ft. Default 0.25.
    pub bundle_width_ft: f64,
    /// Bag friction while a canopy segment pays out, lb. Default 1700 (the paper's fit).
    pub bag_friction_lb: f64,
    /// Apply the crossflow normal force to canopy nodes. Default true.
    pub normal_force: bool,
    /// Apply skin friction to canopy nodes. Default true.
    pub skin_friction: bool,
}

impl Default for Canopy {
    fn default() -> Self {
        Self {
            length_ft: 23.0,
            nodes: 20,
            weight_lb: 200.0,
            total_strength_lb: 144_000.0,
            break_strain: 0.05,
            bundle_width_ft: 0.25,
            bag_friction_lb: 1700.0,
            normal_force: true,
            skin_friction: true,
        }
    }
}

/// The deployment bag with the pilot parachute on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bag {
    /// Weight of bag and pilot parachute (and any sabot), lb; the packed lines and canopy
    /// come on top. Default 20.
    pub weight_lb: f64,
    /// Bag diameter, ft: the line bunch's diameter for the optional Reynolds factor.
    /// Default 1.25.
    pub diameter_ft: f64,
    /// Ejection speed relative to the forebody, along the deployment direction, ft/s.
    /// Default 50.
    pub ejection_speed_ft_s: f64,
    /// Extraction stroke: the bag slides along the forebody axis for this distance, ft.
    /// Default 0.
    pub extraction_stroke_ft: f64,
    /// How the paying-out segment leaves the bag. Default `continuous`, whose figures do
    /// not depend on the step; `discrete` is the paper's (docs/model/payout.md).
    pub payout: Payout,
    /// The bag as a rigid body with a mouth and the pilot's bridle, whose snatch loads
    /// converge, or as a point (MODEL.md's, the paper's). Default `body` (docs/model/bag.md).
    pub model: BagModel,
    /// `body`: density of the packed lines and canopy, lb/ft^3, which sets the bag's length
    /// as material leaves (a cylinder of `diameter_ft`). Default 30 (hand packed; Knacke's
    /// manual gives about 20 to 40 lb/ft^3 from hand to pressure packing).
    pub packing_density_lb_ft3: f64,
    /// The bag's own drag area, ft^2, at its centre (either model; with the pilot's
    /// aerodynamics). Default 0.
    pub cds_ft2: f64,
    /// `body`: the bag's own crossflow load along its length. Default `none`.
    pub crossflow: BagCrossflow,
    /// `body`: friction coefficient mu of the line over the mouth's lip: the tension
    /// outside over the restraint inside is exp(mu x wrap angle), the angle between the
    /// leaving segment and the mouth's axis (the capstan law). Default 0 (no lip friction).
    pub lip_friction: f64,
    /// `body`: the velocity packed material leaves the bag with, into the node it joins.
    /// Default `centre` (docs/model/bag.md, "The step, in order").
    pub exit_velocity: ExitVelocity,
}

impl Default for Bag {
    fn default() -> Self {
        Self {
            weight_lb: 20.0,
            diameter_ft: 1.25,
            ejection_speed_ft_s: 50.0,
            extraction_stroke_ft: 0.0,
            payout: Payout::Continuous,
            model: BagModel::Body,
            packing_density_lb_ft3: 30.0,
            cds_ft2: 0.0,
            crossflow: BagCrossflow::None,
            lip_friction: 0.0,
            exit_velocity: ExitVelocity::Centre,
        }
    }
}

/// How material leaves the bag (docs/model/payout.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Payout {
    /// The paper's: a node leaves the bag whole, at the bag with the bag's velocity, when
    /// the start-of-step tension of the full-length segment before it beats its tie; that
    /// segment snaps taut at the payout speed (the node jerk), and the step has already
    /// applied that jerk to the bag, a drag that grows with the step.
    Discrete,
    /// As `discrete`, but the node leaves in the step its segment comes taut (the
    /// end-of-step tension beats its tie), so the step never applies an untied segment's
    /// jerk to the bag (docs/model/payout.md). Mass and momentum exact, as in `discrete`.
    Crossing,
    /// The paying-out segment's rest length follows the payout at zero strain, its new
    /// material merged into the node before it (mass and momentum exact); at full length
    /// the next node is released at zero strain with that node's velocity, so nothing
    /// snaps. Node masses are the symmetric lumping (the riser whole to node 1). The
    /// default.
    #[default]
    Continuous,
}

/// The bag as a body (docs/model/bag.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BagModel {
    /// A point that carries the pilot parachute and lets line leave towards any side
    /// (MODEL.md, the paper's cases).
    Point,
    /// A rigid cylinder in the plane with an attitude: the line leaves through a mouth at
    /// its forward end, the pilot parachute pulls on a bridle at its back end, and the
    /// line's tension at the mouth turns it. Needs `payout: continuous`. The default.
    #[default]
    Body,
}

/// The crossflow load on a body bag (docs/model/bag.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BagCrossflow {
    /// None: the bag turns only under the line and the bridle. The default.
    #[default]
    None,
    /// The viscous crossflow drag of a circular cylinder (Allen and Perkins' crossflow
    /// model of inclined bodies, with the case's cylinder table `aero.cylinder_cd_vs_mach`
    /// read at the local crossflow Mach number) along the bag's length, at the local
    /// velocity of each point, the turn included: a side force and a moment that damps the
    /// turn.
    Cylinder,
}

/// The velocity packed material leaves a body bag with (docs/model/bag.md, "The step, in
/// order"). Linear momentum is exact under both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ExitVelocity {
    /// The bag centre's velocity; the centre of what stays keeps it. The default.
    #[default]
    Centre,
    /// The mouth's, with the bag's turn (the velocity of the point the material leaves
    /// from); what stays moves on as the rigid body it is, its new centre at the rigid
    /// body's velocity there and its rate kept.
    Mouth,
}

/// What the bag and pilot do once the vent is out (`bag.model: body`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AfterCanopyStretch {
    /// The bag stays on the vent and the pilot keeps pulling it through the bridle (the
    /// paper's pilot-to-vent arrangement). The default.
    #[default]
    Attached,
    /// Bag and pilot leave the vent: from canopy stretch the vent is a free node.
    Released,
}

/// The pilot parachute, open from t = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Pilot {
    /// Drag area against Mach: (Mach, CDS ft^2) points, Mach strictly increasing; linear
    /// between, constant past the ends. Default: MODEL.md's starting table.
    pub cds_ft2_vs_mach: Vec<(f64, f64)>,
    /// Factor on the table (the app's pilot slider). Default 1.
    pub cds_scale: f64,
    /// `bag.model: body`: weight of the pilot parachute, lb, a body of its own at the
    /// bridle's end, taken out of `bag.weight_lb`. Default 5.
    pub weight_lb: f64,
    /// `bag.model: body`: bridle length from the bag's back to the pilot, ft. Default 15.
    pub bridle_length_ft: f64,
    /// `bag.model: body`: bridle strength, lb. Default 20000.
    pub bridle_strength_lb: f64,
    /// `bag.model: body`: bridle strain at that strength; with the strength, the bridle's
    /// stiffness (one elastic, damped member). Default 0.05.
    pub bridle_elongation: f64,
    /// `bag.model: body`: the bag on the vent after canopy stretch, or gone. Default
    /// `attached`.
    pub after_canopy_stretch: AfterCanopyStretch,
    /// Filling time of the pilot parachute, s: its drag area ramps linearly from 0 at
    /// t = 0 (the bag's own drag, `bag.cds_ft2`, is all there is) to the table's at this
    /// time. Default 0 (open at t = 0, MODEL.md).
    pub fill_time_s: f64,
}

impl Default for Pilot {
    fn default() -> Self {
        Self {
            cds_ft2_vs_mach: vec![
                (0.0, 9.0),
                (0.8, 8.5),
                (1.0, 7.0),
                (1.2, 5.0),
                (1.4, 4.5),
                (2.0, 4.0),
            ],
            cds_scale: 1.0,
            weight_lb: 5.0,
            bridle_length_ft: 15.0,
            bridle_strength_lb: 20000.0,
            bridle_elongation: 0.05,
            after_canopy_stretch: AfterCanopyStretch::Attached,
            fill_time_s: 0.0,
        }
    }
}

/// Line ties: stows that hold a node in the bag until the tension breaks them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ties {
    /// Spacing along the lines from the attach point up to and including the skirt, ft.
    /// Default 3.333.
    pub spacing_ft: f64,
    /// Strength of each tie, lb; 0 means no ties. Default 150.
    pub strength_lb: f64,
    /// Explicit arc positions, ft, used instead of `spacing_ft` when given. Default none.
    pub positions_ft: Option<Vec<f64>>,
}

impl Default for Ties {
    fn default() -> Self {
        Self {
            spacing_ft: 3.333,
            strength_lb: 150.0,
            positions_ft: None,
        }
    }
}

/// Which Mach number the crossflow coefficient table is read at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CrossflowMach {
    /// The crossflow Mach number |v_n|/a, the way cylinder data are tabulated (default).
    Normal,
    /// The node's full Mach number |v|/a, as the paper's notation f(M_inf) suggests.
    Freestream,
}

/// The skin-friction coefficient's constant c_A0 in C_A = c_A0 / Re^0.2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SkinFriction {
    /// 0.37, as the paper prints it (default).
    Paper,
    /// 0.074, Prandtl's turbulent flat plate (0.37 may be the paper's slip).
    Prandtl,
}

impl SkinFriction {
    /// The constant c_A0.
    pub fn c_a0(self) -> f64 {
        match self {
            SkinFriction::Paper => 0.37,
            SkinFriction::Prandtl => 0.074,
        }
    }
}

/// How the chain's distributed aerodynamic load is lumped onto its nodes (MODEL.md
/// section 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeLoad {
    /// The paper's: node i takes segment i's load, along segment i's direction alone. A
    /// one-sided tangent: under cross flow the result moves with the node count.
    Paper,
    /// Node i takes segment i's load along the centred tangent unit(t_(i-1) + t_i): the
    /// line's direction at the node to second order (default: converges with node count).
    Centred,
    /// Each segment is a strip with its own direction and the mean velocity of its ends;
    /// half its load goes to each end (the paying-out segment's all to node k). The
    /// consistent lumping of a cable finite element.
    Segment,
}

impl NodeLoad {
    /// Every scheme, in the order the app lists them.
    pub const ALL: [NodeLoad; 3] = [NodeLoad::Centred, NodeLoad::Segment, NodeLoad::Paper];

    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            NodeLoad::Paper => "paper",
            NodeLoad::Centred => "centred",
            NodeLoad::Segment => "segment",
        }
    }
}

/// Aerodynamic laws and their switches.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Aero {
    /// Aerodynamic loads on the lines and canopy. Default true.
    pub chain: bool,
    /// Pilot parachute drag on the bag. Default true.
    pub pilot: bool,
    /// Forebody drag. Default true.
    pub forebody: bool,
    /// 2-D flat plate drag coefficient: the crossflow coefficient at Mach 0. Default 2.0.
    pub flat_plate_cd: f64,
    /// Circular cylinder crossflow drag against Mach (Gowen & Perkins, NACA TN 2960), scaled
    /// so that its first value becomes `flat_plate_cd`.
    pub cylinder_cd_vs_mach: Vec<(f64, f64)>,
    /// Which Mach number reads that table. Default `normal`.
    pub crossflow_mach: CrossflowMach,
    /// Apply the drag-crisis factor on the crossflow Reynolds number. Default false.
    pub reynolds_factor: bool,
    /// Circular cylinder drag against Reynolds number (the drag crisis), interpolated in
    /// log10(Re); the factor is this over the Mach table's first value.
    pub cylinder_cd_vs_reynolds: Vec<(f64, f64)>,
    /// Skin-friction constant. Default `paper` (0.37).
    pub skin_friction: SkinFriction,
    /// How the chain's load is lumped onto nodes. Default `centred` (the resolved model;
    /// `paper` is the paper's own scheme).
    pub node_load: NodeLoad,
}

impl Default for Aero {
    fn default() -> Self {
        Self {
            chain: true,
            pilot: true,
            forebody: true,
            flat_plate_cd: 2.0,
            cylinder_cd_vs_mach: vec![
                (0.0, 1.20),
                (0.4, 1.20),
                (0.5, 1.25),
                (0.6, 1.32),
                (0.7, 1.42),
                (0.8, 1.55),
                (0.9, 1.75),
                (1.0, 2.10),
                (1.1, 2.00),
                (1.2, 1.80),
                (1.4, 1.65),
                (1.6, 1.55),
                (1.8, 1.52),
                (2.0, 1.49),
                (2.4, 1.42),
                (2.9, 1.34),
                (4.0, 1.30),
            ],
            crossflow_mach: CrossflowMach::Normal,
            reynolds_factor: false,
            cylinder_cd_vs_reynolds: vec![
                (1e4, 1.15),
                (3e4, 1.2),
                (1e5, 1.2),
                (1.5e5, 1.15),
                (2e5, 0.9),
                (2.5e5, 0.6),
                (3.5e5, 0.32),
                (4.5e5, 0.2),
                (7e5, 0.3),
                (1e6, 0.35),
                (2e6, 0.45),
                (3e6, 0.5),
                (5e6, 0.6),
                (1e7, 0.65),
            ],
            skin_friction: SkinFriction::Paper,
            node_load: NodeLoad::Centred,
        }
    }
}

/// The time integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// One-step explicit Euler, the paper's: positions advance with the old velocities.
    Euler,
    /// Semi-implicit (symplectic) Euler: velocities first, positions with the new
    /// velocities (default).
    Symplectic,
    /// Symplectic Euler with the segment tensions taken implicitly (linearised about the
    /// start of the step, one banded solve along the chain): stable at any Courant number,
    /// so the step is set by accuracy instead of the lines' wave speed. Not the paper's.
    ImplicitTension,
}

impl Integrator {
    /// The largest stable Courant number for the chain's highest mode at damping `b0`
    /// (MODEL.md section 6); `None` when no step is stable.
    pub fn courant_limit(self, b0: f64) -> Option<f64> {
        match self {
            Integrator::Euler if b0 <= 0.0 => None,
            Integrator::Euler => Some(2.0 * b0),
            Integrator::Symplectic => Some((4.0 * b0 * b0 + 1.0).sqrt() - 2.0 * b0),
            Integrator::ImplicitTension => Some(f64::INFINITY),
        }
    }
}

/// Time stepping and recording.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Solver {
    /// Integration scheme. Default `symplectic`.
    pub integrator: Integrator,
    /// Tensile damping constant B0 (1/2 is critical). Default 0.425 (85 % of critical, the
    /// paper's).
    pub damping_b0: f64,
    /// Time step as a fraction of the fastest segment's wave transit time. Default 0.25.
    pub courant: f64,
    /// A fixed time step, s, instead of the Courant rule. Default none.
    pub dt_s: Option<f64>,
    /// End of the run if canopy stretch is not reached first, s. Default 1.
    pub t_end_s: f64,
    /// Spacing of the recorded samples, s (events are recorded too). Default 0.001.
    pub sample_interval_s: f64,
    /// Run even when the run's estimate passes the work limit (a minute at the reference
    /// rate, docs/guide/limits.md); `--long` on the command line sets it. Default false.
    pub allow_long: bool,
}

impl Default for Solver {
    fn default() -> Self {
        Self {
            integrator: Integrator::Symplectic,
            damping_b0: 0.425,
            courant: 0.25,
            dt_s: None,
            t_end_s: 1.0,
            sample_interval_s: 0.001,
            allow_long: false,
        }
    }
}

/// How loads are reported (MODEL.md section 7's tensions, read the way a test reads its load
/// cells).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Loads {
    /// Length of the window after line stretch and after canopy stretch in which the largest
    /// riser tension is that event's snatch load, s. Default `None`: twice the wave transit
    /// time of the whole chain, 2 (s_L / c_L + s_C / c_C) (19 ms for F-111), the time the
    /// jerk of the event takes to reach the riser and come back from the far end. The run
    /// goes on past canopy stretch for this long (loads only; the timeline ends at canopy
    /// stretch).
    pub snatch_window_s: Option<f64>,
    /// Cut-off of the telemetry filter, Hz: a 2nd-order Butterworth low-pass run forward and
    /// backward over each tension's step-by-step record, the combined response -3 dB at this
    /// frequency. Default `None`: off, the loads are reported raw only. Must be under half
    /// the step rate.
    pub filter_hz: Option<f64>,
}

// The named options read by name (`named.rs`).
named_option!(Payout { Discrete => "discrete", Crossing => "crossing", Continuous => "continuous" });
named_option!(BagModel { Point => "point", Body => "body" });
named_option!(BagCrossflow { None => "none", Cylinder => "cylinder" });
named_option!(ExitVelocity { Centre => "centre", Mouth => "mouth" });
named_option!(AfterCanopyStretch { Attached => "attached", Released => "released" });
named_option!(CrossflowMach { Normal => "normal", Freestream => "freestream" });
named_option!(SkinFriction { Paper => "paper", Prandtl => "prandtl" });
named_option!(NodeLoad { Paper => "paper", Centred => "centred", Segment => "segment" });
named_option!(Integrator { Euler => "euler", Symplectic => "symplectic", ImplicitTension => "implicit_tension" });
