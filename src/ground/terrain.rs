//! The ground's shape (`terrain.*`): where each wheel's rim meets it. [`Terrain::Flat`] is the
//! plane of before (its contact point is [`super::lowest_rim_point`] and its height `z -
//! ground_height`, the same code and bits); a slope is a plane with a tilted normal (the same
//! closed form with the normal for z); a ditch or a step is a profile along a horizontal
//! direction, the same across it, made of straight pieces joined by circular arcs tangent to
//! them (C1: the normal turns continuously, so the contact point moves continuously over an
//! edge). A step lower than its edge and corner radii together is an S of the two arcs.
//!
//! The contact point of a wheel is the point of its (zero-width) rim of greatest penetration,
//! the rim point q(theta) = c + r (cos theta e1 + sin theta e2) that minimizes the signed
//! distance d(q) to the surface (negative inside). The height is that distance, measured along
//! the surface normal at q's closest surface point; the law acts along that normal and its
//! tangent plane.
//!
//! The minimum is found by Newton on theta from the rim point facing the surface point closest
//! to the centre, with the analytic first and second derivatives of d along the rim (d's
//! Hessian is zero over a straight piece and (I - n n^T) / rho' over an arc, rho' the distance
//! to the arc's centre, negative for a concave arc), stopping when the step in theta is below
//! [`THETA_TOL`] (at most [`NEWTON_MAX`] iterations), bisecting its bracket of the minimum when
//! a step leaves it, and restarted from any of [`RIM_SAMPLES`] rim points deeper than its
//! minimum where the rim reaches two pieces (`docs/model.md`, "Terrain", says why each). Over a
//! straight piece the start is the answer (the plane's closed form) and no iteration runs. Why that start: with the wheel's plane
//! containing the profile's normal (a wheel rolling straight across an edge) it is exact, since
//! the rim point on the line from the centre to its closest surface point is the deepest; with a
//! tilted wheel Newton corrects it in two or three iterations. On a concave arc d's second
//! derivative along the rim is r (1 - r / rho') at the minimum, positive only while the arc's
//! radius is at least the wheel's: why a tighter concave corner is refused (the rim would touch
//! it at two points and the one contact point would jump between them).

use super::rim::{AngleBracket, Rim};
use crate::height_map::HeightMap;
use crate::params::{TerrainKind, TerrainParams};
use nalgebra::Vector3;

/// Newton on the rim angle stops when its step is below this, rad: the rim point is then placed
/// to r 1e-12 (3e-14 m on the default wheel), and the height, stationary there, to far less.
pub const THETA_TOL: f64 = 1e-12;
/// The most Newton iterations on the rim angle (two to five are the rule; bisections of a
/// bracket take up to 40 more).
pub const NEWTON_MAX: usize = 60;
/// Rim points sampled (evenly, the start among them) for a deeper minimum than Newton's first.
pub const RIM_SAMPLES: usize = 12;

/// Where one wheel's rim meets the ground: the rim point of greatest penetration (world), the
/// unit outward normal of the surface there, and the signed distance along it (negative
/// pressing), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RimContact {
    pub point: Vector3<f64>,
    pub normal: Vector3<f64>,
    pub height: f64,
}

/// The ground's shape.
///
/// A profile is held inline (half a kilobyte) rather than boxed, so that the Ground stays
/// `Copy`: there is one per scene, reached by reference from every evaluation, so the size
/// costs nothing where it runs.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Terrain {
    /// The plane z = `contact.ground_height` (handled by the Ground's own code, as before).
    Flat,
    /// The plane n . x = offset.
    Plane { normal: Vector3<f64>, offset: f64 },
    /// A profile along a horizontal direction.
    Profile(Profile),
    /// A height map, z = `base` + the map's interpolation (`ground/map_contact.rs` has its
    /// contact); the map is interned for the process ([`crate::height_map`] says why).
    Map { map: &'static HeightMap, base: f64 },
}

/// A piece of a profile, in the profile's (s, z) plane.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Piece {
    /// The points p + u t, u in [lo, hi] (infinite at the profile's ends); the solid on the
    /// right of t (normal (-t.z, t.s)).
    Line { p: [f64; 2], t: [f64; 2], lo: f64, hi: f64 },
    /// The points c + rho u for the unit u within the angle `half` of the unit `mid` (kept as
    /// `cos_half` and the sector's two end directions, mid turned by -half and +half, so that
    /// the distance needs no trigonometry); convex: the solid
    /// inside the circle (normal outward from c), else outside it (normal towards c).
    Arc { c: [f64; 2], rho: f64, mid: [f64; 2], cos_half: f64, ends: [[f64; 2]; 2], convex: bool },
}

/// The most pieces of a profile (the ditch's nine).
const PIECES: usize = 9;

/// A profile z(s) + `base` along the unit horizontal `dir`, with s = dir . (x, y) - `origin`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    dir: [f64; 2],
    origin: f64,
    base: f64,
    pieces: [Piece; PIECES],
    len: usize,
}

/// The signed distance of a point to the surface with what the rim search needs of it.
#[derive(Debug, Clone, Copy)]
struct Distance {
    d: f64,
    /// Unit normal at the closest surface point, world.
    normal: Vector3<f64>,
    /// The unit tangent of the profile there (normal to `normal` in the profile's plane), world.
    tangent: Vector3<f64>,
    /// d's Hessian is kappa tangent tangent^T: 0 on a line, +-1 / (distance to the arc's centre).
    kappa: f64,
    piece: usize,
}

const UP: [f64; 2] = [1.0, 0.0];
const INF: f64 = f64::INFINITY;
const FRAC_PI_4: f64 = std::f64::consts::FRAC_PI_4;
const FRAC_PI_2: f64 = std::f64::consts::FRAC_PI_2;

fn line(p: [f64; 2], t: [f64; 2], lo: f64, hi: f64) -> Piece {
    Piece::Line { p, t, lo, hi }
}

/// A quarter circle about the direction at angle `mid`.
fn arc(c: [f64; 2], rho: f64, mid: f64, convex: bool) -> Piece {
    arc_spanning(c, rho, mid, FRAC_PI_4, convex)
}

/// The arc of directions within `half` of the angle `mid`.
fn arc_spanning(c: [f64; 2], rho: f64, mid: f64, half: f64, convex: bool) -> Piece {
    let unit = |a: f64| [crate::math::cos(a), crate::math::sin(a)];
    Piece::Arc {
        c,
        rho,
        mid: unit(mid),
        cos_half: crate::math::cos(half),
        ends: [unit(mid - half), unit(mid + half)],
        convex,
    }
}

/// A step lower than its two radii: no vertical riser but an S of the corner's concave arc and
/// the edge's convex one, tangent to each other at the inflection point s = 0 (their centres
/// k + e apart, the inflection dividing that line as k to e). At h = e + k it is the riser's
/// profile with a riser of no length, so the shape is continuous in the height.
fn low_step(h: f64, e: f64, k: f64) -> [Piece; 4] {
    let big = k + e;
    let dz = h - big;
    let ds = (big * big - dz * dz).sqrt();
    let (corner, edge) = ([-ds * k / big, k], [ds * e / big, h - e]);
    // The direction from the corner's centre to the edge's, at the inflection.
    let a = crate::math::atan2(dz, ds);
    let half = 0.5 * (a + FRAC_PI_2);
    [
        line([corner[0], 0.0], UP, -INF, 0.0),
        arc_spanning(corner, k, 0.5 * (a - FRAC_PI_2), half, false),
        arc_spanning(edge, e, 0.5 * a + 3.0 * FRAC_PI_4, half, true),
        line([edge[0], h], UP, 0.0, INF),
    ]
}

impl Terrain {
    /// The terrain the parameters describe through `base` (`contact.ground_height`). The
    /// parameters are validated ([`crate::params::Params::validate`]): radii that fit.
    pub fn new(t: &TerrainParams, base: f64) -> Terrain {
        let dir = [crate::math::cos(t.direction), crate::math::sin(t.direction)];
        let (e, k) = (t.edge_radius, t.corner_radius);
        let pieces = match t.kind {
            TerrainKind::Flat => return Terrain::Flat,
            // Validation refuses a height_map whose map is not loaded; were it missing here
            // anyway, the flat plane rather than a panic.
            TerrainKind::HeightMap => {
                return crate::height_map::interned(t.map).map_or(Terrain::Flat, |map| Terrain::Map { map, base });
            }
            TerrainKind::Slope => {
                let (s, c) = crate::math::sin_cos(t.slope);
                let normal = Vector3::new(-s * dir[0], -s * dir[1], c);
                let p0 = Vector3::new(t.position * dir[0], t.position * dir[1], base);
                return Terrain::Plane { normal, offset: normal.dot(&p0) };
            }
            TerrainKind::Ditch => {
                let (w, depth) = (t.width, t.depth);
                vec![
                    line([-e, 0.0], UP, -INF, 0.0),
                    arc([-e, -e], e, FRAC_PI_4, true),
                    line([0.0, -e], [0.0, -1.0], 0.0, depth - e - k),
                    arc([k, k - depth], k, -3.0 * FRAC_PI_4, false),
                    line([k, -depth], UP, 0.0, w - 2.0 * k),
                    arc([w - k, k - depth], k, -FRAC_PI_4, false),
                    line([w, k - depth], [0.0, 1.0], 0.0, depth - e - k),
                    arc([w + e, -e], e, 3.0 * FRAC_PI_4, true),
                    line([w + e, 0.0], UP, 0.0, INF),
                ]
            }
            TerrainKind::Step if t.height >= e + k => {
                let h = t.height;
                vec![
                    line([-k, 0.0], UP, -INF, 0.0),
                    arc([-k, k], k, -FRAC_PI_4, false),
                    line([0.0, k], [0.0, 1.0], 0.0, h - e - k),
                    arc([e, h - e], e, 3.0 * FRAC_PI_4, true),
                    line([e, h], UP, 0.0, INF),
                ]
            }
            TerrainKind::Step => low_step(t.height, e, k).to_vec(),
        };
        let mut p = Profile { dir, origin: t.position, base, pieces: [pieces[0]; PIECES], len: pieces.len() };
        p.pieces[..pieces.len()].copy_from_slice(&pieces);
        Terrain::Profile(p)
    }

    /// Where a wheel of radius r, centre `c` and unit axle `axis` (world) meets a terrain that
    /// is not [`Terrain::Flat`] (which the Ground handles itself). A wheel lying flat on the
    /// surface (its axle within 1e-12 of the normal) rests on its centre, as on flat ground.
    pub fn rim_contact(&self, c: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> RimContact {
        match self {
            Terrain::Flat => unreachable!("the flat ground's contact is the Ground's own"),
            Terrain::Plane { normal, offset } => {
                let point = super::lowest_rim_point_along(c, axis, r, normal);
                RimContact { point, normal: *normal, height: normal.dot(&point) - offset }
            }
            Terrain::Profile(p) => p.rim_contact(c, axis, r),
            Terrain::Map { map, base } => super::map_contact::rim_contact(map, *base, c, axis, r),
        }
    }

    /// The surface height and outward unit normal over the horizontal point (x, y): the
    /// highest surface point there (a ditch's or step's walls are vertical, so over a wall the
    /// top of it). For plots and tests; the contact uses [`Terrain::rim_contact`].
    pub fn surface(&self, x: f64, y: f64, base: f64) -> (f64, Vector3<f64>) {
        // (`base` is the flat ground's height; the others carry their own.)
        match self {
            Terrain::Flat => (base, Vector3::z()),
            Terrain::Plane { normal, offset } => ((offset - normal.x * x - normal.y * y) / normal.z, *normal),
            Terrain::Profile(p) => p.surface(x, y),
            Terrain::Map { map, base } => {
                let s = map.sample(x, y);
                let n = Vector3::new(-s.zx, -s.zy, 1.0);
                (base + s.z, n / n.norm())
            }
        }
    }
}

impl Profile {
    fn rim_contact(&self, c: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> RimContact {
        let at_centre = self.distance(c);
        let n0 = at_centre.normal;
        let down = n0 - axis * axis.dot(&n0);
        let m = down.norm();
        if r == 0.0 || m < 1e-12 {
            return RimContact { point: *c, normal: n0, height: at_centre.d };
        }
        let e1 = -down / m;
        let rim = Rim { c, r, e1, e2: axis.cross(&e1) };
        let start = c - down * (r / m);
        let first = self.distance(&start);
        let mut best = if first.kappa == 0.0 && first.piece == at_centre.piece {
            // A straight piece under the centre and the rim point facing it: the plane's closed form.
            RimContact { point: start, normal: first.normal, height: first.d }
        } else {
            self.newton(&rim, 0.0, first)
        };
        // A wheel whose plane is oblique to the profile near a wall or corner may reach deeper
        // elsewhere on its rim (another local minimum): samples around it, and Newton from one
        // deeper than the minimum found. Where none is, the result is untouched (on a straight
        // piece the closed form stays, to the bit).
        // (Only where the rim reaches two pieces or more: one piece alone has one minimum.)
        let samples = if self.pieces_within(c, r) > 1 { RIM_SAMPLES } else { 1 };
        for j in 1..samples {
            let theta = j as f64 * (std::f64::consts::TAU / RIM_SAMPLES as f64);
            let d = self.distance(&rim.at(theta).0);
            if d.d < best.height {
                let other = self.newton(&rim, theta, d);
                if other.height < best.height {
                    best = other;
                }
            }
        }
        best
    }

    /// Newton on the rim angle from `theta` (where the distance is `first`) to the nearest
    /// minimum of the distance along the rim.
    fn newton(&self, rim: &Rim<'_>, mut theta: f64, first: Distance) -> RimContact {
        let start = theta;
        let mut at = (rim.at(theta).0, first);
        // The deepest point visited: where the minimum is on a kink of the distance (a rim cut
        // deep through an edge's block, across the line where two faces are equally near)
        // Newton does not settle, and its last iterate may be higher than an earlier one.
        let mut deepest = at;
        let mut bracket = AngleBracket::default();
        for _ in 0..NEWTON_MAX {
            let (q, dq) = rim.at(theta);
            let d = if theta == start { first } else { self.distance(&q) };
            at = (q, d);
            if d.d < deepest.1.d {
                deepest = at;
            }
            let g1 = d.normal.dot(&dq);
            let td = d.tangent.dot(&dq);
            let g2 = d.kappa * td * td + d.normal.dot(&(rim.c - q));
            let step = bracket.step(theta, g1, g2);
            if step.abs() < THETA_TOL {
                break;
            }
            theta += step;
        }
        let (q, d) = if deepest.1.d < at.1.d - 1e-12 { deepest } else { at };
        RimContact { point: q, normal: d.normal, height: d.d }
    }

    /// The highest surface point over (x, y) and its normal: the pieces that are over s (an arc
    /// at its one point over s within its sector; a vertical wall at none: its ends are the
    /// arcs').
    fn surface(&self, x: f64, y: f64) -> (f64, Vector3<f64>) {
        let s = self.dir[0] * x + self.dir[1] * y - self.origin;
        let mut best = (-INF, [0.0, 1.0]);
        for piece in &self.pieces[..self.len] {
            match *piece {
                Piece::Line { p, t, lo, hi } if t[0].abs() > 1e-15 => {
                    let u = (s - p[0]) / t[0];
                    let z = p[1] + u * t[1];
                    if (lo..=hi).contains(&u) && z > best.0 {
                        best = (z, [-t[1], t[0]]);
                    }
                }
                Piece::Line { .. } => {}
                Piece::Arc { c, rho, mid, cos_half, convex, .. } => {
                    let ds = s - c[0];
                    if ds.abs() > rho {
                        continue;
                    }
                    let dz = (rho * rho - ds * ds).sqrt();
                    for vz in [dz, -dz] {
                        let u = [ds / rho, vz / rho];
                        let z = c[1] + vz;
                        if u[0] * mid[0] + u[1] * mid[1] >= cos_half - 1e-12 && z > best.0 {
                            best = (z, if convex { u } else { [-u[0], -u[1]] });
                        }
                    }
                }
            }
        }
        let (z, n) = best;
        (z + self.base, Vector3::new(n[0] * self.dir[0], n[0] * self.dir[1], n[1]))
    }

    /// How many pieces are within `radius` of a world point.
    fn pieces_within(&self, x: &Vector3<f64>, radius: f64) -> usize {
        let s = self.dir[0] * x.x + self.dir[1] * x.y - self.origin;
        let z = x.z - self.base;
        let r2 = radius * radius;
        self.pieces[..self.len].iter().filter(|piece| piece_distance(piece, s, z).0 <= r2).count()
    }

    /// The signed distance of a world point to the profile's surface: the nearest piece's.
    fn distance(&self, x: &Vector3<f64>) -> Distance {
        let s = self.dir[0] * x.x + self.dir[1] * x.y - self.origin;
        let z = x.z - self.base;
        let mut best = (INF, [0.0, 1.0], 0.0, 0.0, 0);
        for (i, piece) in self.pieces[..self.len].iter().enumerate() {
            let (dist, n, d, kappa) = piece_distance(piece, s, z);
            if dist < best.0 {
                best = (dist, n, d, kappa, i);
            }
        }
        let (_, n, d, kappa, piece) = best;
        let (dx, dy) = (self.dir[0], self.dir[1]);
        Distance {
            d,
            normal: Vector3::new(n[0] * dx, n[0] * dy, n[1]),
            tangent: Vector3::new(-n[1] * dx, -n[1] * dy, n[0]),
            kappa,
            piece,
        }
    }
}

/// One piece's squared distance to the profile point (s, z), the normal at its closest point,
/// the signed distance along that normal and the curvature kappa of [`Distance`].
fn piece_distance(piece: &Piece, s: f64, z: f64) -> (f64, [f64; 2], f64, f64) {
    match *piece {
        Piece::Line { p, t, lo, hi } => {
            let u = ((s - p[0]) * t[0] + (z - p[1]) * t[1]).clamp(lo, hi);
            let (qs, qz) = (p[0] + u * t[0], p[1] + u * t[1]);
            let n = [-t[1], t[0]];
            let (ds, dz) = (s - qs, z - qz);
            (ds * ds + dz * dz, n, ds * n[0] + dz * n[1], 0.0)
        }
        Piece::Arc { c, rho, mid, cos_half, ends, convex } => {
            let (vs, vz) = (s - c[0], z - c[1]);
            let radial = (vs * vs + vz * vz).sqrt();
            let u = if radial > 0.0 { [vs / radial, vz / radial] } else { mid };
            // The direction of the closest arc point: u within the sector, else its nearer end.
            let dir = if u[0] * mid[0] + u[1] * mid[1] >= cos_half {
                u
            } else if mid[0] * u[1] - mid[1] * u[0] >= 0.0 {
                ends[1]
            } else {
                ends[0]
            };
            let (qs, qz) = (c[0] + rho * dir[0], c[1] + rho * dir[1]);
            let n = if convex { dir } else { [-dir[0], -dir[1]] };
            let (ds, dz) = (s - qs, z - qz);
            let kappa = if convex { 1.0 } else { -1.0 } / radial.max(1e-300);
            (ds * ds + dz * dz, n, ds * n[0] + dz * n[1], kappa)
        }
    }
}
