//! The framing rules: which part of the forebody frame the view shows. The app's
//! double-click, its "Fit run" and follow modes, and `linesail render --frame` all take their
//! view box from here, so that a picture frames what the app frames (docs/guide/app.md,
//! "Framing").

use super::frame::ViewBox;
use super::scene::Scene;
use glam::DVec2;
use serde::{Deserialize, Serialize};

// The fitted boxes' margin lives with the box (`frame.rs`), so that the scene fits itself
// without reaching into the framing rules, which read the scene: the layers run one way.
pub use super::frame::FIT_MARGIN;

/// The bag region's side as a fraction of the stretched chain (`lines.length_ft` +
/// `canopy.length_ft`): 0.4 shows 29 ft about the F-111's bag, room for its 11 ft
/// overshoot on either side.
pub const BAG_REGION_FRACTION: f64 = 0.4;

/// Which part of a run a view box frames.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Framing {
    /// The whole run so far: every sample's chain, bag and pilot, and the forebody. The
    /// picture holds still while the time moves (the app's "Fit run").
    #[default]
    Run,
    /// The chain and bag at the instants shown, from the attach point to the pilot
    /// parachute, with [`FIT_MARGIN`]; the forebody's nose is left out.
    Chain,
    /// The bag region: a square [`BAG_REGION_FRACTION`] of the stretched chain on a side,
    /// centred on the bag at the last instant shown.
    Bag,
}

impl Framing {
    /// Every framing, in the order menus list them.
    pub const ALL: [Framing; 3] = [Framing::Run, Framing::Chain, Framing::Bag];

    /// The name `linesail render --frame` takes.
    pub fn name(self) -> &'static str {
        match self {
            Framing::Run => "run",
            Framing::Chain => "chain",
            Framing::Bag => "bag",
        }
    }

    /// The framing named `s` (`run`, `chain` or `bag`).
    pub fn parse(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| format!("`{s}` is not a framing: run, chain or bag"))
    }
}

/// What the view keeps in view while the time moves.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Follow {
    /// The view box stays where the user left it.
    #[default]
    Off,
    /// The box keeps its size and is centred on the bag at each instant.
    Bag,
    /// The box is the chain's, [`Framing::Chain`], at each instant.
    Chain,
}

impl Follow {
    /// Every mode, in the order menus list them.
    pub const ALL: [Follow; 3] = [Follow::Off, Follow::Bag, Follow::Chain];

    /// The mode's name in the app.
    pub fn name(self) -> &'static str {
        match self {
            Follow::Off => "off",
            Follow::Bag => "bag",
            Follow::Chain => "chain",
        }
    }
}

impl Scene {
    /// The bag at the last instant shown (a body bag's centre), ft.
    pub fn last_bag(&self) -> Option<DVec2> {
        self.instants.last().map(|i| i.bag)
    }

    /// [`Framing::Chain`]: the box of every instant's chain, bag and pilot.
    pub fn chain_box(&self) -> ViewBox {
        let pts = self.instants.iter().flat_map(|i| {
            let ends = i.bag_body.map(|b| [b.mouth, b.back]);
            i.chain()
                .chain(std::iter::once(i.pilot))
                .chain(ends.into_iter().flatten())
        });
        ViewBox::fit(pts, FIT_MARGIN).unwrap_or_else(|| self.fit())
    }

    /// [`Framing::Bag`]: the bag region at the last instant shown.
    pub fn bag_box(&self) -> ViewBox {
        let half = 0.5 * BAG_REGION_FRACTION * self.chain_length_ft.max(1.0);
        Self::centred(self.last_bag().unwrap_or(DVec2::ZERO), DVec2::splat(half))
    }

    /// The box of half-size `half` (ft) centred on `c` (ft).
    pub fn centred(c: DVec2, half: DVec2) -> ViewBox {
        ViewBox::new(c - half, c + half)
    }

    /// The box `framing` gives, `run` being the whole run's (which a scene of a few instants
    /// cannot know).
    pub fn framed(&self, framing: Framing, run: impl FnOnce() -> ViewBox) -> ViewBox {
        match framing {
            Framing::Run => run(),
            Framing::Chain => self.chain_box(),
            Framing::Bag => self.bag_box(),
        }
    }

    /// The box `follow` keeps at this scene's last instant, from `current`, the box shown
    /// before (`None` when nothing follows).
    pub fn followed(&self, follow: Follow, current: Option<ViewBox>) -> Option<ViewBox> {
        match follow {
            Follow::Off => None,
            Follow::Chain => Some(self.chain_box()),
            Follow::Bag => {
                let half = current.map_or_else(|| 0.5 * self.bag_box().size(), |b| 0.5 * b.size());
                Some(Self::centred(self.last_bag()?, half))
            }
        }
    }
}
