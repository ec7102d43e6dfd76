//! The terrain as parameters: [`TerrainParams`] (`terrain.*`), its rows of the parameter table
//! and the rules between them. Apart from `table.rs` and `ContactParams` because the terrain
//! is the ground's shape, not its law: a group of its own with its own rules (a concave corner
//! no tighter than the wheel, edges that fit the depth). The geometry it describes is
//! `crate::ground::terrain`; the why of each choice is docs/model.md, "Terrain".

use super::ranges::Range;
use super::rows::{FIXED, Row, choice, real};
use super::{Params, TERRAIN_KIND_CHOICES, TerrainKind};
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The shape of the ground: a profile along the horizontal direction `direction` (the angle
/// from world x), the same across it, through `contact.ground_height` at the profile
/// coordinate s = 0, with s = x cos(direction) + y sin(direction) - `position`. Only the
/// fields of the chosen `kind` are read. The default is the flat plane, on which the ground
/// is exactly the plane of before the terrain existed (the same code and bits).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerrainParams {
    pub kind: TerrainKind,
    /// Where the feature starts along `direction`, m: the ditch's near wall, the step's riser,
    /// the line about which the slope tilts.
    pub position: f64,
    /// The direction the profile runs along (the ditch is crossed, the step climbed and the
    /// slope rises along it), rad from world x.
    pub direction: f64,
    /// Ditch: distance between its walls, m.
    pub width: f64,
    /// Ditch: depth of its floor below the ground, m.
    pub depth: f64,
    /// Step: rise of the upper level over the lower one, m.
    pub height: f64,
    /// Radius of the convex edges (the ditch's rims, the step's top edge), m.
    pub edge_radius: f64,
    /// Radius of the concave corners (the ditch's floor corners, the step's foot), m: at least
    /// the wheel's, so that the rim touches the corner at one point.
    pub corner_radius: f64,
    /// Slope: the angle of the plane's rise along `direction`, rad.
    pub slope: f64,
    /// Height map: the content hash of the loaded map ([`crate::height_map::content_hash`]),
    /// 0 for none. Not the file's name and not the map: the parameters stay `Copy` and the
    /// same bits wherever they are copied; the name is the FMU instance's or the CLI's
    /// (`terrain.file`), the map is in [`crate::height_map`]'s store under this hash. Not in a
    /// parameter file (a file names the map by `terrain.file`, which `Params::load` reads).
    #[serde(skip)]
    pub map: u64,
}

impl Default for TerrainParams {
    fn default() -> Self {
        TerrainParams {
            kind: TerrainKind::Flat,
            position: 0.0,
            direction: 0.0,
            width: 0.08,
            depth: 0.06,
            height: 0.05,
            edge_radius: 0.005,
            corner_radius: 0.04,
            slope: 0.0,
            map: 0,
        }
    }
}

const LENGTH: Range = Range::new(0.0, 10.0, "0 to 10 m");

pub(super) const TERRAIN: &[Row] = &[
    choice(
        "terrain.kind",
        "Shape of the ground: flat (the plane contact.ground_height), ditch, step or slope, as a profile along terrain.direction, or height_map (terrain.file)",
        TERRAIN_KIND_CHOICES,
        |p| p.terrain.kind as usize,
        |p, v| p.terrain.kind = TerrainKind::ALL[v.min(TerrainKind::ALL.len() - 1)],
    ),
    real(
        "terrain.position",
        "m",
        "Where the terrain's feature starts along terrain.direction (the ditch's near wall, the step's riser, the slope's hinge line), from the world origin",
        FIXED,
        Range::new(-100.0, 100.0, "within 100 m of the world origin"),
        |p, _| &mut p.terrain.position,
    ),
    real(
        "terrain.direction",
        "rad",
        "Horizontal direction the terrain's profile runs along, from world x (the ditch is crossed, the step climbed, the slope rises along it)",
        FIXED,
        Range::new(-7.0, 7.0, "an angle within +-7 rad"),
        |p, _| &mut p.terrain.direction,
    ),
    real("terrain.width", "m", "Ditch: distance between its walls", FIXED, LENGTH, |p, _| &mut p.terrain.width),
    real("terrain.depth", "m", "Ditch: depth of its floor below the ground", FIXED, LENGTH, |p, _| {
        &mut p.terrain.depth
    }),
    real(
        "terrain.height",
        "m",
        "Step: rise of the upper level over the lower one (below terrain.edge_radius + terrain.corner_radius the riser is an S of the two arcs)",
        FIXED,
        LENGTH,
        |p, _| &mut p.terrain.height,
    ),
    real(
        "terrain.edge_radius",
        "m",
        "Radius of the rounded convex edges (the ditch's rims, the step's top edge); positive",
        FIXED,
        LENGTH,
        |p, _| &mut p.terrain.edge_radius,
    ),
    real(
        "terrain.corner_radius",
        "m",
        "Radius of the concave corners (the ditch's floor corners, the step's foot); at least wheel.radius",
        FIXED,
        LENGTH,
        |p, _| &mut p.terrain.corner_radius,
    ),
    real(
        "terrain.slope",
        "rad",
        "Slope: angle of the plane's rise along terrain.direction (through contact.ground_height at terrain.position)",
        FIXED,
        Range::new(-1.0, 1.0, "within +-1 rad (57 degrees)"),
        |p, _| &mut p.terrain.slope,
    ),
];

/// The rules between the terrain's fields and the wheel (their ranges are the rows'), for the
/// chosen kind only: a positive size, convex edges rounded (so that the contact point moves
/// continuously over them), concave corners no tighter than the wheel (a tighter one touches
/// the rim at two points and the one contact point jumps between them), and a ditch's radii
/// fitting it (edge and corner on one wall within its depth, two corners within its width; a
/// step lower than its two radii is an S of them instead of a riser).
pub(super) fn check_terrain(p: &Params) -> Result<()> {
    let t = &p.terrain;
    let r = p.wheel_radius;
    let positive = |name: &str, v: f64| {
        if v > 0.0 { Ok(()) } else { Err(Error::param(name, v, "must be positive for this terrain.kind")) }
    };
    match t.kind {
        TerrainKind::Flat | TerrainKind::Slope => return Ok(()),
        TerrainKind::HeightMap => {
            return match crate::height_map::interned(t.map) {
                Some(_) => Ok(()),
                None if t.map == 0 => Err(Error::param(
                    "terrain.kind",
                    "height_map",
                    "needs a map: set terrain.file to a height map file",
                )),
                None => Err(Error::DataFile(format!(
                    "the height map of content hash {:016x} is not loaded in this process (set terrain.file)",
                    t.map
                ))),
            };
        }
        TerrainKind::Ditch => {
            positive("terrain.width", t.width)?;
            positive("terrain.depth", t.depth)?;
        }
        TerrainKind::Step => positive("terrain.height", t.height)?,
    }
    positive("terrain.edge_radius", t.edge_radius)?;
    if t.corner_radius < r {
        return Err(Error::param(
            "terrain.corner_radius",
            t.corner_radius,
            format!(
                "must be at least the wheel's radius wheel.radius = {r} m (a tighter concave corner touches the rim at two points)"
            ),
        ));
    }
    // A step lower than its radii is an S of its two arcs; a ditch's walls go down to its floor.
    if t.kind == TerrainKind::Ditch && t.edge_radius + t.corner_radius > t.depth {
        return Err(Error::param(
            "terrain.edge_radius",
            t.edge_radius,
            format!(
                "with terrain.corner_radius = {} m does not fit the ditch's wall: their sum must be at most terrain.depth = {} m",
                t.corner_radius, t.depth
            ),
        ));
    }
    if t.kind == TerrainKind::Ditch && 2.0 * t.corner_radius > t.width {
        return Err(Error::param(
            "terrain.corner_radius",
            t.corner_radius,
            format!("twice it must be at most the ditch's width terrain.width = {} m (two floor corners)", t.width),
        ));
    }
    Ok(())
}

/// A parameter file's text (JSON if `path` ends in `.json`, else TOML) as parameters, with
/// its `terrain.file` (a String, which `TerrainParams` has no place for) taken out and its map
/// loaded, resolved against the file's directory.
pub(super) fn parse_param_file(text: &str, path: &Path) -> Result<Params> {
    let bad = |e: &dyn std::fmt::Display| Error::ParamFile(format!("{}: {e}", path.display()));
    let json = path.extension().is_some_and(|e| e == "json");
    // Without a terrain.file the file is read as it always was (the same messages).
    let (mut p, file): (Params, Option<String>) = if json {
        let mut v: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(&e))?;
        let file = v.get_mut("terrain").and_then(|t| t.as_object_mut()).and_then(|t| t.remove("file"));
        let file = match file {
            None => None,
            Some(serde_json::Value::String(s)) => Some(s),
            Some(other) => return Err(bad(&format!("terrain.file = {other}: must be a string"))),
        };
        (serde_json::from_value(v).map_err(|e| bad(&e))?, file)
    } else {
        let mut v: toml::Table = toml::from_str(text).map_err(|e| bad(&e))?;
        let file = v.get_mut("terrain").and_then(|t| t.as_table_mut()).and_then(|t| t.remove("file"));
        let file = match file {
            None => None,
            Some(toml::Value::String(s)) => Some(s),
            Some(other) => return Err(bad(&format!("terrain.file = {other}: must be a string"))),
        };
        if file.is_none() {
            (toml::from_str(text).map_err(|e| bad(&e))?, None)
        } else {
            (toml::Value::Table(v).try_into().map_err(|e| bad(&e))?, file)
        }
    };
    if let Some(f) = file.filter(|f| !f.is_empty()) {
        let full = path.parent().unwrap_or(Path::new("")).join(&f);
        p.use_height_map(&full)?;
    }
    Ok(p)
}

impl Params {
    /// Reads the height map at `path` (stored for the process, [`crate::height_map`]) and
    /// makes it this parameter set's (`terrain.map`); `terrain.kind` is left as it is. A file
    /// that cannot be read or is malformed is refused naming it and the line.
    pub fn use_height_map(&mut self, path: &Path) -> Result<()> {
        let map = crate::height_map::load(path, &path.display().to_string())?;
        self.terrain.map = map.hash();
        Ok(())
    }
}
