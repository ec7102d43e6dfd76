//! A height map read from a file (`terrain.kind = height_map`, `terrain.file`): the grid of
//! heights, its interpolation and the process-wide store of the maps loaded.
//!
//! # The file
//! CSV, comma-separated; blank lines and lines starting with `#` are skipped (they still count
//! in the line numbers of a message). The first other line is the header: three numbers, the
//! origin x0 and y0 and the spacing h, in m (h > 0). Every line after it is one row of heights
//! in m, all rows of the same length, at least 2 rows of at least 2: row j (0-based) is
//! y = y0 + j h and column i is x = x0 + i h. The world height is `contact.ground_height` plus
//! the map's value, so a map of zeros is the flat plane (through the general terrain path).
//!
//! # The interpolation
//! The tensor product of two cubic Catmull-Rom splines (a bicubic Hermite surface whose node
//! slopes are central differences, one-sided at the map's border): C1 (height and gradient
//! continuous across cells, the curvature not), exact on planes (it reproduces every bilinear
//! function, which is why a map sampled from a slope gives the slope's contact), the gradient
//! and second derivatives analytic. Outside the map the height is the nearest edge point's
//! (the coordinates clamped to the map): continuous, with the gradient across the border
//! dropped to zero, so a map whose border is not level has a kink there.
//!
//! # Where a map lives
//! `Params` is `Copy` and read everywhere, so it holds only the map's content hash
//! (`terrain.map`); the name the host gave is the FMU instance's (or the CLI's), and the map
//! itself is interned here by that hash, once per content per process, and never freed: the
//! `Ground` (which is `Copy` too, and built from `Params` by every scene) then holds a
//! `&'static HeightMap` with no reference counting on the evaluation path and no change to
//! any code that copies a ground or a parameter set. The cost is the memory of every distinct
//! map a process ever loads (8 bytes a point), which is what a study's worker would hold anyway.

use crate::error::{Error, Result};
use std::path::Path;
use std::sync::Mutex;

/// A grid of heights with its interpolation ([`HeightMap::sample`]).
pub struct HeightMap {
    /// The file as it was named when read, for messages.
    pub name: String,
    x0: f64,
    y0: f64,
    h: f64,
    nx: usize,
    ny: usize,
    /// Row-major: z[j nx + i] at (x0 + i h, y0 + j h).
    z: Vec<f64>,
    hash: u64,
}

/// The map's height and its first and second derivatives at a horizontal point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub z: f64,
    pub zx: f64,
    pub zy: f64,
    pub zxx: f64,
    pub zxy: f64,
    pub zyy: f64,
}

impl std::fmt::Debug for HeightMap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "HeightMap({}, {}x{} at h = {} m, hash {:016x})", self.name, self.nx, self.ny, self.h, self.hash)
    }
}

/// Two maps are the same map when their contents are (the hash of the file's bytes).
impl PartialEq for HeightMap {
    fn eq(&self, other: &Self) -> bool {
        self.hash == other.hash
    }
}

/// 64-bit FNV-1a of the file's bytes: the map's identity in `Params` and in an FMU state. Not
/// a cryptographic hash (nothing here is secret or adversarial: a state is checked field by
/// field anyway), but deterministic across builds and platforms, which std's SipHash with its
/// per-process keys is not; a crate for eight lines is not worth its audit.
pub fn content_hash(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    // 0 means "no map" in `TerrainParams::map`.
    h.max(1)
}

fn malformed(name: &str, line: usize, what: impl std::fmt::Display) -> Error {
    Error::DataFile(format!("height map {name}, line {line}: {what}"))
}

fn numbers(name: &str, line: usize, text: &str) -> Result<Vec<f64>> {
    text.split(',')
        .enumerate()
        .map(|(k, cell)| {
            let cell = cell.trim();
            let x: f64 = cell
                .parse()
                .map_err(|_| malformed(name, line, format!("column {}: `{cell}` is not a number", k + 1)))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(malformed(name, line, format!("column {}: {x} is not finite", k + 1)))
            }
        })
        .collect()
}

impl HeightMap {
    /// Parses the file's text (`name` for messages); any fault is refused naming the file and
    /// the line.
    pub fn parse(name: &str, bytes: &[u8]) -> Result<HeightMap> {
        let text = std::str::from_utf8(bytes).map_err(|e| {
            let line = bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1;
            malformed(name, line, "not UTF-8 text")
        })?;
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(k, l)| (k + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let Some((hl, header)) = lines.next() else {
            return Err(malformed(name, 1, "no header (x0, y0, spacing in m) and no heights"));
        };
        let head = numbers(name, hl, header)?;
        let [x0, y0, h] = head[..] else {
            return Err(malformed(
                name,
                hl,
                format!("the header must be three numbers, x0, y0 and the spacing in m; it has {}", head.len()),
            ));
        };
        if h <= 0.0 {
            return Err(malformed(name, hl, format!("the spacing {h} m must be positive")));
        }
        let (mut z, mut nx, mut ny, mut last) = (Vec::new(), 0, 0, hl);
        for (l, row) in lines {
            let v = numbers(name, l, row)?;
            if ny == 0 {
                nx = v.len();
            } else if v.len() != nx {
                return Err(malformed(name, l, format!("{} heights where the rows above have {nx}", v.len())));
            }
            z.extend(v);
            ny += 1;
            last = l;
        }
        if nx < 2 || ny < 2 {
            return Err(malformed(name, last, format!("{nx} x {ny} heights: a map needs at least 2 x 2")));
        }
        Ok(HeightMap { name: name.to_string(), x0, y0, h, nx, ny, z, hash: content_hash(bytes) })
    }

    /// The hash of the file's contents ([`content_hash`]).
    pub fn hash(&self) -> u64 {
        self.hash
    }

    /// Origin, spacing and the number of points along x and y.
    pub fn grid(&self) -> (f64, f64, f64, usize, usize) {
        (self.x0, self.y0, self.h, self.nx, self.ny)
    }

    /// The height and its derivatives at (x, y), interpolated ([module docs](self)).
    pub fn sample(&self, x: f64, y: f64) -> Sample {
        let (ix, wx) = weights(x, self.x0, self.h, self.nx);
        let (iy, wy) = weights(y, self.y0, self.h, self.ny);
        let mut s = Sample { z: 0.0, zx: 0.0, zy: 0.0, zxx: 0.0, zxy: 0.0, zyy: 0.0 };
        for b in 0..4 {
            let Some(j) = node(iy, b, self.ny) else { continue };
            // The row's 1D spline and its derivatives in x.
            let (mut r0, mut r1, mut r2) = (0.0, 0.0, 0.0);
            for a in 0..4 {
                let Some(i) = node(ix, a, self.nx) else { continue };
                let zij = self.z[j * self.nx + i];
                r0 += wx[0][a] * zij;
                r1 += wx[1][a] * zij;
                r2 += wx[2][a] * zij;
            }
            s.z += wy[0][b] * r0;
            s.zx += wy[0][b] * r1;
            s.zxx += wy[0][b] * r2;
            s.zy += wy[1][b] * r0;
            s.zxy += wy[1][b] * r1;
            s.zyy += wy[2][b] * r0;
        }
        s
    }
}

/// Node `k` (0..4) of the four around cell `i` (nodes i - 1 .. i + 2), if it is on the map.
fn node(i: usize, k: usize, n: usize) -> Option<usize> {
    (i + k).checked_sub(1).filter(|&m| m < n)
}

/// The cell of coordinate `x` on a line of `n` nodes from `x0` at spacing `h`, and the weights
/// of its four nodes (i - 1 .. i + 2) for the value and its first and second derivatives in x:
/// the cubic Hermite polynomial on the cell with Catmull-Rom slopes (central differences, the
/// one-sided difference at an end node). Outside the line, the end's value and no derivative.
fn weights(x: f64, x0: f64, h: f64, n: usize) -> (usize, [[f64; 4]; 3]) {
    let t = (x - x0) / h;
    let last = (n - 2) as f64;
    let outside = !(0.0..=last + 1.0).contains(&t);
    let (i, u) = if t <= 0.0 || t.is_nan() {
        (0, 0.0)
    } else if t >= last + 1.0 {
        (n - 2, 1.0)
    } else {
        let i = (t.floor() as usize).min(n - 2);
        (i, t - i as f64)
    };
    // Slopes at nodes i and i + 1 (per cell) as weights of the nodes i - 1 .. i + 2.
    let m0 = if i == 0 { [0.0, -1.0, 1.0, 0.0] } else { [-0.5, 0.0, 0.5, 0.0] };
    let m1 = if i + 2 == n { [0.0, -1.0, 1.0, 0.0] } else { [0.0, -0.5, 0.0, 0.5] };
    let (u2, u3) = (u * u, u * u * u);
    // Hermite basis (h00, h10, h01, h11) and its first and second derivatives in u.
    let basis = [
        [2.0 * u3 - 3.0 * u2 + 1.0, u3 - 2.0 * u2 + u, -2.0 * u3 + 3.0 * u2, u3 - u2],
        [6.0 * u2 - 6.0 * u, 3.0 * u2 - 4.0 * u + 1.0, -6.0 * u2 + 6.0 * u, 3.0 * u2 - 2.0 * u],
        [12.0 * u - 6.0, 6.0 * u - 4.0, -12.0 * u + 6.0, 6.0 * u - 2.0],
    ];
    let mut w = [[0.0; 4]; 3];
    for (d, b) in basis.iter().enumerate() {
        let scale = match d {
            _ if outside && d > 0 => 0.0,
            0 => 1.0,
            1 => 1.0 / h,
            _ => 1.0 / (h * h),
        };
        for k in 0..4 {
            w[d][k] = scale * (b[1] * m0[k] + b[3] * m1[k]);
        }
        w[d][1] += scale * b[0];
        w[d][2] += scale * b[2];
    }
    (i, w)
}

/// The maps loaded in this process, by content ([module docs](self)).
static MAPS: Mutex<Vec<&'static HeightMap>> = Mutex::new(Vec::new());

fn maps() -> std::sync::MutexGuard<'static, Vec<&'static HeightMap>> {
    // A panic elsewhere while holding the lock leaves the list as it was (pushes are atomic).
    MAPS.lock().unwrap_or_else(|e| e.into_inner())
}

/// The loaded map of content hash `hash`, if any.
pub fn interned(hash: u64) -> Option<&'static HeightMap> {
    maps().iter().copied().find(|m| m.hash == hash)
}

/// `map` in the store (the one already there if its contents were loaded before).
pub fn intern(map: HeightMap) -> &'static HeightMap {
    let mut list = maps();
    if let Some(m) = list.iter().copied().find(|m| m.hash == map.hash) {
        return m;
    }
    let m: &'static HeightMap = Box::leak(Box::new(map));
    list.push(m);
    m
}

/// Reads, checks and stores the map in `path` (named `name` in messages); one already loaded
/// with the same contents is not parsed again.
pub fn load(path: &Path, name: &str) -> Result<&'static HeightMap> {
    let bytes = std::fs::read(path).map_err(|e| Error::DataFile(format!("height map {name}: {e}")))?;
    if let Some(m) = interned(content_hash(&bytes)) {
        return Ok(m);
    }
    Ok(intern(HeightMap::parse(name, &bytes)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(text: &str) -> Result<HeightMap> {
        HeightMap::parse("m.csv", text.as_bytes())
    }

    #[test]
    fn the_interpolation_reproduces_a_plane_and_the_nodes() {
        let mut text = String::from("# a plane\n-0.1, 0.2, 0.05\n");
        for j in 0..5 {
            let row: Vec<String> =
                (0..6).map(|i| format!("{}", 0.3 * (-0.1 + 0.05 * i as f64) - 0.2 * (0.2 + 0.05 * j as f64))).collect();
            text += &row.join(",");
            text += "\n";
        }
        let m = map(&text).unwrap();
        for (x, y) in [(-0.1, 0.2), (0.0, 0.3), (0.013, 0.271), (0.149, 0.399)] {
            let s = m.sample(x, y);
            assert!((s.z - (0.3 * x - 0.2 * y)).abs() < 1e-15, "{x} {y}: {s:?}");
            assert!((s.zx - 0.3).abs() < 1e-13 && (s.zy + 0.2).abs() < 1e-13, "{s:?}");
            assert!(s.zxx.abs() < 1e-10 && s.zxy.abs() < 1e-10 && s.zyy.abs() < 1e-10, "{s:?}");
        }
        // Outside: the nearest edge point's height, no slope across the border.
        let s = m.sample(-1.0, 0.3);
        assert!((s.z - (0.3 * -0.1 - 0.2 * 0.3)).abs() < 1e-15 && s.zx == 0.0 && (s.zy + 0.2).abs() < 1e-13);
    }

    #[test]
    fn the_derivatives_are_the_values_differences() {
        let m = map("0,0,0.1\n0,0.01,0,0\n0.02,0.03,-0.01,0\n0,0.01,0.02,0.04\n0,0,0,0.01\n").unwrap();
        let eps = 1e-6;
        for (x, y) in [(0.05, 0.05), (0.13, 0.21), (0.27, 0.13), (0.1 + 1e-3, 0.2 - 1e-3)] {
            let s = m.sample(x, y);
            let dx = (m.sample(x + eps, y).z - m.sample(x - eps, y).z) / (2.0 * eps);
            let dy = (m.sample(x, y + eps).z - m.sample(x, y - eps).z) / (2.0 * eps);
            let dxx = (m.sample(x + eps, y).zx - m.sample(x - eps, y).zx) / (2.0 * eps);
            let dxy = (m.sample(x, y + eps).zx - m.sample(x, y - eps).zx) / (2.0 * eps);
            let dyy = (m.sample(x, y + eps).zy - m.sample(x, y - eps).zy) / (2.0 * eps);
            for (a, b) in [(s.zx, dx), (s.zy, dy), (s.zxx, dxx), (s.zxy, dxy), (s.zyy, dyy)] {
                assert!((a - b).abs() < 1e-6 * (1.0 + b.abs()), "({x}, {y}): {a} vs {b}");
            }
        }
        // C1 across a cell border (x = 0.1): value and slope continuous.
        let (a, b) = (m.sample(0.1 - 1e-12, 0.15), m.sample(0.1 + 1e-12, 0.15));
        assert!((a.z - b.z).abs() < 1e-12 && (a.zx - b.zx).abs() < 1e-9 && (a.zy - b.zy).abs() < 1e-9);
    }

    #[test]
    fn a_malformed_file_is_refused_naming_the_line() {
        for (text, line, what) in [
            ("", "line 1", "no header"),
            ("0,0\n1,2\n3,4\n", "line 1", "three numbers"),
            ("0,0,0\n1,2\n3,4\n", "line 1", "must be positive"),
            ("0,0,-1\n1,2\n3,4\n", "line 1", "must be positive"),
            ("# c\n0,0,0.1\n1,2\n3,4,5\n", "line 4", "3 heights where the rows above have 2"),
            ("0,0,0.1\n1,2\n3,x\n", "line 3", "column 2: `x` is not a number"),
            ("0,0,0.1\n1,nan\n3,4\n", "line 2", "not finite"),
            ("0,0,0.1\n1,inf\n3,4\n", "line 2", "not finite"),
            ("0,0,0.1\n1,2,3\n", "line 2", "at least 2 x 2"),
            ("0,0,0.1\n1\n2\n", "line 3", "at least 2 x 2"),
        ] {
            let e = map(text).unwrap_err().to_string();
            assert!(e.contains("m.csv") && e.contains(line) && e.contains(what), "{text:?}: {e}");
        }
    }
}
