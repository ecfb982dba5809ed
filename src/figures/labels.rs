//! Label placement in pixel space: text boxes, collision tests and candidate search.
//!
//! Every mark is an oriented box ([`Obb`]): a text box (possibly rotated), a marker's bounding
//! square, or a line segment (a box of zero height along it). Two marks collide when the
//! separating-axis test finds no axis that parts them. A label's text box is estimated from
//! its font size alone (the SVG names a family, the viewer picks the font): width
//! [`CHAR_WIDTH_EM`] em per character, height 1 em, centred on the text's anchor.

/// A point in pixels, y down.
pub type Px = (f64, f64);

/// Estimated advance per character, em (DejaVu Sans digits are 0.64 em, most lower case less).
pub const CHAR_WIDTH_EM: f64 = 0.62;

/// The estimated (width, height) of `text` at `size` px.
pub fn text_size(text: &str, size: f64) -> (f64, f64) {
    (CHAR_WIDTH_EM * size * text.chars().count() as f64, size)
}

/// An oriented box: centre, unit direction of its width, half width and half height, px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obb {
    pub c: Px,
    pub u: Px,
    pub hw: f64,
    pub hh: f64,
}

impl Obb {
    /// An axis-aligned box centred at `c`, `w` × `h` px.
    pub fn rect(c: Px, w: f64, h: f64) -> Self {
        Self {
            c,
            u: (1.0, 0.0),
            hw: 0.5 * w,
            hh: 0.5 * h,
        }
    }

    /// A segment from `p` to `q`, thickened by `half_width` px each side and at the ends.
    pub fn segment(p: Px, q: Px, half_width: f64) -> Self {
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let len = dx.hypot(dy);
        let u = if len > 0.0 {
            (dx / len, dy / len)
        } else {
            (1.0, 0.0)
        };
        Self {
            c: (0.5 * (p.0 + q.0), 0.5 * (p.1 + q.1)),
            u,
            hw: 0.5 * len + half_width,
            hh: half_width,
        }
    }

    /// This box grown by `pad` px on every side.
    pub fn padded(&self, pad: f64) -> Self {
        Self {
            hw: self.hw + pad,
            hh: self.hh + pad,
            ..*self
        }
    }

    fn v(&self) -> Px {
        (-self.u.1, self.u.0)
    }

    /// Half the extent of the box projected on the unit `axis`.
    fn radius(&self, axis: Px) -> f64 {
        let v = self.v();
        self.hw * dot(self.u, axis).abs() + self.hh * dot(v, axis).abs()
    }

    /// The four corners.
    pub fn corners(&self) -> [Px; 4] {
        let v = self.v();
        let (a, b) = (
            (self.u.0 * self.hw, self.u.1 * self.hw),
            (v.0 * self.hh, v.1 * self.hh),
        );
        [
            (self.c.0 - a.0 - b.0, self.c.1 - a.1 - b.1),
            (self.c.0 + a.0 - b.0, self.c.1 + a.1 - b.1),
            (self.c.0 + a.0 + b.0, self.c.1 + a.1 + b.1),
            (self.c.0 - a.0 + b.0, self.c.1 - a.1 + b.1),
        ]
    }

    /// Whether the two boxes overlap (separating-axis test).
    pub fn hits(&self, o: &Obb) -> bool {
        let d = (o.c.0 - self.c.0, o.c.1 - self.c.1);
        [self.u, self.v(), o.u, o.v()]
            .into_iter()
            .all(|axis| dot(d, axis).abs() <= self.radius(axis) + o.radius(axis))
    }

    /// Whether the box lies inside the axis-aligned rectangle `[x0, x1] × [y0, y1]`.
    pub fn inside(&self, (x0, y0, x1, y1): (f64, f64, f64, f64)) -> bool {
        self.corners()
            .iter()
            .all(|&(x, y)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
    }
}

fn dot(a: Px, b: Px) -> f64 {
    a.0 * b.0 + a.1 * b.1
}

/// The marks labels must keep clear of, each with a cost for covering it and an owner (the
/// label that may touch it: a contour label sits on its own line).
#[derive(Debug, Clone, Default)]
pub struct Obstacles {
    marks: Vec<Mark>,
}

#[derive(Debug, Clone)]
struct Mark {
    b: Obb,
    cost: f64,
    owner: Option<usize>,
    /// A label or leader (leaders do not cross these).
    label: bool,
}

impl Obstacles {
    /// A drawn line segment.
    pub fn add_line(&mut self, b: Obb, owner: Option<usize>) {
        self.push(b, LINE, owner, false);
    }

    /// A marker.
    pub fn add_marker(&mut self, b: Obb, owner: Option<usize>) {
        self.push(b, SOLID, owner, false);
    }

    /// A placed label.
    pub fn add_label(&mut self, b: Obb) {
        self.push(b, SOLID, None, true);
    }

    /// A placed leader: a line later labels keep off, and later leaders do not cross.
    pub fn add_leader(&mut self, b: Obb, owner: usize) {
        self.push(b, LINE, Some(owner), true);
    }

    fn push(&mut self, b: Obb, cost: f64, owner: Option<usize>, label: bool) {
        self.marks.push(Mark {
            b,
            cost,
            owner,
            label,
        });
    }

    /// The summed cost of the marks `b` covers, skipping those owned by `owner`.
    pub fn cost(&self, b: &Obb, owner: Option<usize>) -> f64 {
        self.marks
            .iter()
            .filter(|m| m.owner.is_none() || m.owner != owner)
            .filter(|m| m.b.hits(b))
            .map(|m| m.cost)
            .sum()
    }
}

/// Cost of a mark that is a line (a label crossing it is struck through).
pub const LINE: f64 = 1.0;
/// Cost of a marker or another label (covering one hides it).
pub const SOLID: f64 = 4.0;

/// A label placed beside a point marker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLabel {
    /// The text box (axis-aligned).
    pub boxed: Obb,
    /// A leader from the marker to the box, when the box sits away from it.
    pub leader: Option<(Px, Px)>,
    /// The obstacles' cost the box (and leader) cover: 0 when clear.
    pub cost: f64,
}

/// Gaps between a marker's edge and a level label's box tried first, px.
const NEAR_GAPS: [f64; 7] = [2.0, 5.0, 9.0, 14.0, 20.0, 28.0, 38.0];
/// Gaps tried last, for points among dense parallel lines where the nearest gap wide enough
/// for a level text box can be a hundred pixels away.
const FAR_GAPS: [f64; 10] = [
    50.0, 64.0, 80.0, 98.0, 118.0, 140.0, 165.0, 190.0, 220.0, 250.0,
];
/// Beyond this gap a leader joins the label to its marker, px.
const LEADER_FROM_GAP: f64 = 8.0;

/// Directions tried around a point, in order of preference (right-above first), as angles
/// in degrees counter-clockwise from +x (on screen, y down).
const DIRECTIONS: [f64; 16] = [
    45.0, 0.0, -45.0, 90.0, -90.0, 135.0, 180.0, -135.0, 22.5, -22.5, 67.5, -67.5, 112.5, 157.5,
    -112.5, -157.5,
];

/// The first clear spot for a `w` × `h` text box by the marker of radius `r` at `p`, inside
/// `frame`: at [`NEAR_GAPS`] in [`DIRECTIONS`] order, then at [`FAR_GAPS`] (with a leader),
/// shortest first and horizontal before steep (steep region-map lines are crossed fastest
/// sideways). The cheapest spot when none is clear.
pub fn place_point_label(
    p: Px,
    r: f64,
    (w, h): (f64, f64),
    pad: f64,
    frame: (f64, f64, f64, f64),
    obstacles: &Obstacles,
    owner: usize,
) -> PointLabel {
    let mut best: Option<PointLabel> = None;
    let mut consider = |boxed: Obb, leader: bool| -> Option<PointLabel> {
        if !boxed.inside(frame) {
            return None;
        }
        let leader = leader.then(|| leader_to(p, r, &boxed));
        let mut cost = obstacles.cost(&boxed.padded(pad), Some(owner));
        if let Some((a, b)) = leader {
            // A leader may cross lines and markers, not labels.
            let seg = Obb::segment(a, b, 0.5);
            cost += obstacles
                .marks
                .iter()
                .filter(|m| m.label && m.owner != Some(owner))
                .filter(|m| m.b.hits(&seg))
                .map(|m| m.cost)
                .sum::<f64>();
        }
        let cand = PointLabel {
            boxed,
            leader,
            cost,
        };
        if cost == 0.0 {
            return Some(cand);
        }
        if best.is_none_or(|b| cost < b.cost) {
            best = Some(cand);
        }
        None
    };
    let level = |gap: f64, deg: f64| {
        let a = deg.to_radians();
        let u = (a.cos(), -a.sin());
        let d = r + gap + to_edge(&Obb::rect((0.0, 0.0), w, h), u);
        Obb::rect((p.0 + u.0 * d, p.1 + u.1 * d), w, h)
    };
    for gap in NEAR_GAPS {
        for deg in DIRECTIONS {
            if let Some(c) = consider(level(gap, deg), gap > LEADER_FROM_GAP) {
                return c;
            }
        }
    }
    let mut far: Vec<(f64, f64)> = FAR_GAPS
        .iter()
        .flat_map(|&g| DIRECTIONS.iter().map(move |&d| (g, d)))
        .collect();
    let key = |&(g, d): &(f64, f64)| g * (1.0 + 1.5 * d.to_radians().sin().abs());
    far.sort_by(|a, b| key(a).total_cmp(&key(b)));
    for (gap, deg) in far {
        if let Some(c) = consider(level(gap, deg), true) {
            return c;
        }
    }
    best.unwrap_or(PointLabel {
        boxed: Obb::rect(p, w, h),
        leader: None,
        cost: f64::INFINITY,
    })
}

/// Distance from a box's centre to its edge along the unit direction `d`.
fn to_edge(b: &Obb, d: Px) -> f64 {
    let (a, c) = (dot(d, b.u).abs(), dot(d, b.v()).abs());
    let ea = if a > 1e-12 { b.hw / a } else { f64::INFINITY };
    let ec = if c > 1e-12 { b.hh / c } else { f64::INFINITY };
    ea.min(ec)
}

/// A leader from just off the marker of radius `r` at `p` to just short of the box.
fn leader_to(p: Px, r: f64, b: &Obb) -> (Px, Px) {
    let (dx, dy) = (b.c.0 - p.0, b.c.1 - p.1);
    let len = dx.hypot(dy).max(1e-9);
    let d = (dx / len, dy / len);
    let back = to_edge(b, d) + 1.0;
    (
        (p.0 + d.0 * (r + 1.0), p.1 + d.1 * (r + 1.0)),
        (b.c.0 - d.0 * back, b.c.1 - d.1 * back),
    )
}

/// A label set along a line: its text box centred on the line and turned with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineLabel {
    pub boxed: Obb,
    /// The text's rotation, degrees clockwise on screen (SVG `rotate`), within ±90°.
    pub angle_deg: f64,
    pub cost: f64,
}

/// The spot on segment `p`–`q` for a `w` × `h` label nearest the fraction `prefer` of its
/// length among the cheapest, inside `frame`; `None` when the segment is too short to hold it.
pub fn place_line_label(
    (p, q): (Px, Px),
    (w, h): (f64, f64),
    pad: f64,
    prefer: f64,
    frame: (f64, f64, f64, f64),
    obstacles: &Obstacles,
    owner: usize,
) -> Option<LineLabel> {
    // Read left to right: the direction with +x (or, if vertical, upwards).
    let (mut a, mut b) = (p, q);
    if b.0 < a.0 || (b.0 == a.0 && b.1 > a.1) {
        std::mem::swap(&mut a, &mut b);
    }
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    let end = 0.5 * w + 4.0;
    if len < 2.0 * end {
        return None;
    }
    let u = (dx / len, dy / len);
    let angle_deg = dy.atan2(dx).to_degrees();
    let steps = ((len - 2.0 * end) / 3.0).floor() as usize;
    let mut best: Option<(LineLabel, f64)> = None;
    for i in 0..=steps {
        let s = end + (len - 2.0 * end) * i as f64 / steps.max(1) as f64;
        let c = (a.0 + u.0 * s, a.1 + u.1 * s);
        let boxed = Obb {
            c,
            u,
            hw: 0.5 * w,
            hh: 0.5 * h,
        };
        if !boxed.inside(frame) {
            continue;
        }
        let cost = obstacles.cost(&boxed.padded(pad), Some(owner));
        let off = (s / len - prefer).abs();
        let better = match best {
            None => true,
            Some((b, o)) => cost < b.cost || (cost == b.cost && off < o),
        };
        if better {
            best = Some((
                LineLabel {
                    boxed,
                    angle_deg,
                    cost,
                },
                off,
            ));
        }
    }
    best.map(|(l, _)| l)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_segment_hits_a_box_and_a_parallel_one_does_not() {
        let b = Obb::rect((0.0, 0.0), 20.0, 10.0);
        assert!(Obb::segment((-20.0, -20.0), (20.0, 20.0), 0.5).hits(&b));
        assert!(!Obb::segment((-20.0, 8.0), (20.0, 8.0), 0.5).hits(&b));
        assert!(!Obb::segment((30.0, -20.0), (30.0, 20.0), 0.5).hits(&b));
    }

    #[test]
    fn point_label_moves_off_a_line() {
        let mut obs = Obstacles::default();
        // A diagonal line through the point up-right: the first choice (up-right) is struck.
        obs.add_line(Obb::segment((0.0, 100.0), (100.0, 0.0), 1.0), None);
        let l = place_point_label(
            (50.0, 50.0),
            4.0,
            (20.0, 11.0),
            1.0,
            (0.0, 0.0, 100.0, 100.0),
            &obs,
            0,
        );
        assert_eq!(l.cost, 0.0);
        assert!(!l.boxed.hits(&Obb::segment((0.0, 100.0), (100.0, 0.0), 1.0)));
    }
}
