//! Import one vehicle of a SUMO run as a [`Scenario`].
//!
//! Works on any SUMO network (`netconvert` output), not only the shipped
//! corridor. Inputs:
//!
//! - the network (`*.net.xml[.gz]`): lane lengths, speeds and shapes (z for
//!   the grade), and the `<connection>` elements with `via`, `tl` and
//!   `linkIndex`;
//! - the FCD output (`--fcd-output`, `[.gz]`), streamed: only the chosen
//!   vehicle's records are kept, so multi-GB files need little memory. It
//!   needs the attributes `id`, `lane`, `pos`, `speed`
//!   (`--fcd-output.attributes id,lane,pos,speed`) and a precision of at
//!   least 3 decimals (`--precision 4`) for a clean acceleration;
//! - the traffic-light log (`SaveTLSSwitchStates` or `SaveTLSStates`
//!   timed events): `<tlsState time= id= state=>`.
//!
//! Route distance: the vehicle's lane sequence is expanded into a connected
//! lane path through the net (lanes skipped between two 0.1 s records are
//! recovered by a breadth-first search over connections and lane changes).
//! The position is the sum of the lengths of the lanes left behind plus
//! SUMO's `pos` (the front bumper on the current lane); a lane change keeps
//! the offset. A signal is every connection with a `tl` on that path: its
//! stop line is the end of the incoming lane (minus a `<stopOffset>` that
//! applies to passenger cars), its timeline the log's state
//! character at `linkIndex` (`G`/`g`/`o`/`O` green, `y`/`Y` yellow, `r`/`R`/
//! `u`/`s` red). Time is rebased so the vehicle's first record is t = 0;
//! the SUMO time of t = 0 is kept in the metadata.

use super::{
    LeadSample, Metadata, RouteProfile, Scenario, ScenarioError, Signal, SignalInterval,
    SignalState,
};
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::{HashMap, VecDeque};
use std::io::{BufRead, BufReader};
use std::path::Path;

/// Options of [`import`].
#[derive(Debug, Clone)]
pub struct ImportOptions {
    /// Scenario name (default: `sumo-<vehicle>`).
    pub name: Option<String>,
    /// Lead vehicle length, m (SUMO's FCD does not carry it; SUMO's default
    /// passenger car is 5 m).
    pub lead_length_m: f64,
    /// Signal timeline kept past the trip's end (for the controller's
    /// look-ahead), s; clipped to the end of the FCD file.
    pub lookahead_s: f64,
    /// Command that generated the SUMO run (metadata).
    pub generator: Option<String>,
    /// SUMO version (metadata; default: read from the FCD file's header).
    pub sumo_version: Option<String>,
    /// Simulation seed (metadata; default: read from the FCD file's header).
    pub seed: Option<u64>,
}

impl Default for ImportOptions {
    fn default() -> Self {
        Self {
            name: None,
            lead_length_m: 5.0,
            lookahead_s: 60.0,
            generator: None,
            sumo_version: None,
            seed: None,
        }
    }
}

/// A `<connection>` element as read (attribute texts, resolved against the
/// lanes once the whole network is read).
#[derive(Debug, Clone)]
struct Connection {
    /// `from`: the incoming edge.
    from_edge: String,
    /// `fromLane`: the lane index on the incoming edge.
    from_lane: String,
    /// `to`: the outgoing edge.
    to_edge: String,
    /// `toLane`: the lane index on the outgoing edge.
    to_lane: String,
    /// `via`: the internal lane the connection drives through, if any.
    via: Option<String>,
    /// `tl`: the controlling traffic light, if signalized.
    tl: Option<String>,
    /// `linkIndex`: the connection's index in the traffic light's state.
    link_index: Option<String>,
}

impl Connection {
    fn read(e: &BytesStart) -> Self {
        let g = |k: &[u8]| attr(e, k).unwrap_or_default();
        Self {
            from_edge: g(b"from"),
            from_lane: g(b"fromLane"),
            to_edge: g(b"to"),
            to_lane: g(b"toLane"),
            via: attr(e, b"via"),
            tl: attr(e, b"tl"),
            link_index: attr(e, b"linkIndex"),
        }
    }

    /// The element as error messages name it.
    fn element(&self) -> String {
        format!(
            "<connection from=\"{}\" to=\"{}\" fromLane=\"{}\">",
            self.from_edge, self.to_edge, self.from_lane
        )
    }
}

/// A lane of the network.
#[derive(Debug, Clone)]
struct Lane {
    id: String,
    length: f64,
    speed: f64,
    /// Stop line distance before the lane end (`<stopOffset>`), m.
    stop_offset: f64,
    /// (position along the lane scaled to `length`, grade rad) pieces.
    grade: Vec<(f64, f64)>,
}

/// A successor of a lane.
#[derive(Debug, Clone, Copy)]
struct Arc {
    to: usize,
    /// A lane change to a sibling lane (no longitudinal progress).
    lateral: bool,
    /// (tls index, link index) when the connection is signalized.
    tl: Option<(usize, usize)>,
}

/// The parts of a SUMO network the importer needs.
#[derive(Debug, Default)]
pub struct Network {
    lanes: Vec<Lane>,
    lane_ix: HashMap<String, usize>,
    arcs: Vec<Vec<Arc>>,
    tls_ids: Vec<String>,
    /// The lanes of each edge (internal edges included), by edge id.
    edge_lanes: HashMap<String, Vec<usize>>,
}

/// The road ahead of a vehicle along its route, as read from the network
/// ([`Network::ahead`]): pieces `(offset m from the vehicle, value)`.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadAhead {
    /// Legal speed limit of each lane driven, m/s, junctions' internal
    /// lanes included (a turn's lower speed).
    pub speed_mps: Vec<(f64, f64)>,
    /// Grade, rad (positive uphill), from the lanes' 3-D shapes.
    pub grade_rad: Vec<(f64, f64)>,
    /// Distance covered by the pieces, m (less than asked for where the
    /// route ends or a next edge cannot be reached).
    pub covered_m: f64,
}

fn attr(e: &BytesStart, key: &[u8]) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.as_ref() == key)
        .map(|a| String::from_utf8_lossy(&a.value).into_owned())
}

fn open(path: &Path) -> Result<Box<dyn BufRead>, ScenarioError> {
    let file = path.display().to_string();
    let f = std::fs::File::open(path).map_err(|source| ScenarioError::Io {
        file: file.clone(),
        source,
    })?;
    let mut r = BufReader::with_capacity(1 << 16, f);
    let head = r.fill_buf().map_err(|source| ScenarioError::Io {
        file: file.clone(),
        source,
    })?;
    let gz = head.starts_with(&[0x1f, 0x8b]);
    // A UTF-8 byte-order mark is skipped.
    if head.starts_with(&[0xef, 0xbb, 0xbf]) {
        r.consume(3);
    }
    Ok(if gz {
        Box::new(BufReader::with_capacity(
            1 << 16,
            flate2::bufread::MultiGzDecoder::new(r),
        ))
    } else {
        Box::new(r)
    })
}

/// Streaming XML walker with truncation detection. Calls `f(event, depth)`
/// for start/empty elements and comments.
fn walk(
    path: &Path,
    root: &[&[u8]],
    mut f: impl FnMut(&BytesStart, bool) -> Result<(), ScenarioError>,
    mut comment: impl FnMut(&str),
) -> Result<(), ScenarioError> {
    let file = path.display().to_string();
    let mut reader = Reader::from_reader(open(path)?);
    let mut buf = Vec::with_capacity(4096);
    let mut depth = 0usize;
    let mut open_name = String::new();
    let mut seen_root = false;
    loop {
        let ev = reader.read_event_into(&mut buf).map_err(|e| {
            let msg = e.to_string();
            ScenarioError::Syntax {
                file: file.clone(),
                location: format!("byte {}", reader.buffer_position()),
                message: if msg.contains("end of input")
                    || msg.contains("end of file")
                    || msg.contains("EOF")
                {
                    format!("truncated XML: {msg}")
                } else {
                    msg
                },
            }
        })?;
        match ev {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let empty = matches!(ev, Event::Empty(_));
                if depth == 0 {
                    if !root.contains(&e.name().as_ref()) {
                        return Err(ScenarioError::Syntax {
                            file,
                            location: format!("byte {}", reader.buffer_position()),
                            message: format!(
                                "root element <{}>, expected <{}>",
                                String::from_utf8_lossy(e.name().as_ref()),
                                root.iter()
                                    .map(|r| String::from_utf8_lossy(r).into_owned())
                                    .collect::<Vec<_>>()
                                    .join("> or <")
                            ),
                        });
                    }
                    seen_root = true;
                }
                f(e, empty)?;
                if !empty {
                    depth += 1;
                    open_name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                }
            }
            Event::End(_) => {
                depth = depth.saturating_sub(1);
            }
            Event::Comment(ref c) => comment(&String::from_utf8_lossy(c.as_ref())),
            Event::Eof => break,
            _ => {}
        }
        buf.clear();
    }
    if !seen_root {
        return Err(ScenarioError::Syntax {
            file,
            location: "end of file".into(),
            message: "no XML elements (empty or truncated file)".into(),
        });
    }
    if depth > 0 {
        return Err(ScenarioError::Syntax {
            file,
            location: format!("byte {}", reader.buffer_position()),
            message: format!(
                "truncated XML: file ends with {depth} element(s) still open (last opened <{open_name}>)"
            ),
        });
    }
    Ok(())
}

fn num(file: &str, element: &str, field: &str, s: Option<String>) -> Result<f64, ScenarioError> {
    let s = s.ok_or_else(|| {
        ScenarioError::invalid(file, element, field, "the attribute to be present", "none")
    })?;
    match s.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(ScenarioError::invalid(
            file,
            element,
            field,
            "a finite number",
            format!("{s:?}"),
        )),
    }
}

/// Whether a `<stopOffset>` applies to passenger cars (SUMO: `vClasses`
/// lists the classes it applies to, `exceptions` the ones it does not).
fn stop_offset_applies(e: &BytesStart) -> bool {
    let has =
        |k: &[u8]| attr(e, k).map(|v| v.split_whitespace().any(|c| c == "passenger" || c == "all"));
    has(b"vClasses").unwrap_or(true) && !has(b"exceptions").unwrap_or(false)
}

/// Grade pieces `(from_m, grade_rad)` of a lane from its `shape`
/// attribute; an error names the point that does not parse.
fn grade_pieces(shape: &str, length: f64) -> Result<Vec<(f64, f64)>, String> {
    // SUMO writes "x,y,z", but omits z for points at z = 0 ("x,y").
    let mut pts: Vec<Vec<f64>> = Vec::new();
    for (i, p) in shape.split_whitespace().enumerate() {
        let c: Result<Vec<f64>, _> = p.split(',').map(|c| c.trim().parse::<f64>()).collect();
        match c {
            Ok(c) if (2..=3).contains(&c.len()) && c.iter().all(|x| x.is_finite()) => pts.push(c),
            _ => {
                return Err(format!(
                    "point {i} `{p}`: expected `x,y` or `x,y,z` with finite numbers"
                ))
            }
        }
    }
    if pts.len() < 2 {
        return Err(format!(
            "{} point(s): expected at least 2 points `x,y[,z] x,y[,z] …`",
            pts.len()
        ));
    }
    if pts.iter().all(|p| p.len() < 3) {
        return Ok(vec![(0.0, 0.0)]);
    }
    for p in &mut pts {
        p.resize(3, 0.0);
    }
    let segs: Vec<(f64, f64)> = pts
        .windows(2)
        .map(|w| {
            let h = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            let dz = w[1][2] - w[0][2];
            (h.hypot(dz), if h > 1e-6 { dz.atan2(h) } else { 0.0 })
        })
        .collect();
    let total: f64 = segs.iter().map(|s| s.0).sum();
    let scale = if total > 1e-9 { length / total } else { 0.0 };
    let mut out = Vec::new();
    let mut at = 0.0;
    for (l, g) in segs {
        out.push((at * scale, g));
        at += l;
    }
    Ok(out)
}

impl Network {
    /// Read a SUMO network file (`.net.xml`, optionally gzip'd).
    pub fn read(path: &Path) -> Result<Self, ScenarioError> {
        let file = path.display().to_string();
        let mut net = Network::default();
        let mut edge_ix: HashMap<String, usize> = HashMap::new();
        let mut edge_lanes: Vec<Vec<usize>> = Vec::new();
        let mut cur_edge: Option<usize> = None;
        let mut cur_lane: Option<usize> = None;
        let mut edge_stop: Vec<f64> = Vec::new();
        let mut conns: Vec<Connection> = Vec::new();
        let mut n_el = 0usize;
        walk(
            path,
            &[b"net"],
            |e, empty| {
                n_el += 1;
                match e.name().as_ref() {
                    b"edge" => {
                        cur_lane = None;
                        edge_stop.push(0.0);
                        let id = attr(e, b"id").unwrap_or_default();
                        let ix = edge_lanes.len();
                        edge_ix.insert(id, ix);
                        edge_lanes.push(Vec::new());
                        cur_edge = Some(ix);
                    }
                    b"lane" => {
                        let Some(edge) = cur_edge else { return Ok(()) };
                        let id = attr(e, b"id").unwrap_or_default();
                        let el = format!("<lane id=\"{id}\">");
                        let length = num(&file, &el, "length", attr(e, b"length"))?;
                        let speed = num(&file, &el, "speed", attr(e, b"speed"))?;
                        let shape = attr(e, b"shape").ok_or_else(|| {
                            ScenarioError::invalid(&file, &el, "shape", "the attribute", "none")
                        })?;
                        let grade = grade_pieces(&shape, length).map_err(|m| {
                            ScenarioError::invalid(&file, &el, "shape", m, format!("{shape:?}"))
                        })?;
                        let ix = net.lanes.len();
                        net.lane_ix.insert(id.clone(), ix);
                        net.lanes.push(Lane {
                            id,
                            length,
                            speed,
                            stop_offset: edge_stop[edge],
                            grade,
                        });
                        edge_lanes[edge].push(ix);
                        cur_lane = (!empty).then_some(ix);
                    }
                    b"stopOffset" => {
                        let v = num(&file, "<stopOffset>", "value", attr(e, b"value"))?;
                        if stop_offset_applies(e) {
                            match (cur_lane, cur_edge) {
                                (Some(l), _) => net.lanes[l].stop_offset = v,
                                (None, Some(ed)) => edge_stop[ed] = v,
                                _ => {}
                            }
                        }
                    }
                    b"connection" => conns.push(Connection::read(e)),
                    b"junction" | b"tlLogic" | b"roundabout" | b"location" | b"type" => {
                        cur_edge = None;
                        cur_lane = None;
                    }
                    _ => {}
                }
                Ok(())
            },
            |_| {},
        )?;
        if net.lanes.is_empty() {
            return Err(ScenarioError::Inconsistent {
                file,
                message: "the network has no lanes".into(),
            });
        }
        net.arcs = vec![Vec::new(); net.lanes.len()];
        net.add_connections(conns, file)?;
        net.add_lane_changes(&edge_lanes);
        let mut names: Vec<(String, usize)> = edge_ix.into_iter().collect();
        names.sort_by_key(|(_, ix)| *ix);
        for (name, ix) in names {
            net.edge_lanes
                .insert(name, std::mem::take(&mut edge_lanes[ix]));
        }
        Ok(net)
    }

    /// Add an arc per connection (numbering the traffic lights in the
    /// order their first connection appears).
    fn add_connections(
        &mut self,
        conns: Vec<Connection>,
        file: String,
    ) -> Result<(), ScenarioError> {
        let mut tls_ix: HashMap<String, usize> = HashMap::new();
        for c in conns {
            let el = c.element();
            let src = self
                .lane_ix
                .get(&format!("{}_{}", c.from_edge, c.from_lane))
                .copied();
            let dst = match &c.via {
                Some(v) => self.lane_ix.get(v).copied(),
                None => self
                    .lane_ix
                    .get(&format!("{}_{}", c.to_edge, c.to_lane))
                    .copied(),
            };
            let (Some(src), Some(dst)) = (src, dst) else {
                return Err(ScenarioError::Inconsistent {
                    file,
                    message: format!("{el} refers to a lane that is not in the network"),
                });
            };
            let tl = match (c.tl, c.link_index) {
                (Some(t), Some(li)) => {
                    let link: usize = li.parse().map_err(|_| {
                        ScenarioError::invalid(&file, &el, "linkIndex", "an index ≥ 0", li.clone())
                    })?;
                    let n = tls_ix.len();
                    let t_ix = *tls_ix.entry(t.clone()).or_insert(n);
                    if t_ix == self.tls_ids.len() {
                        self.tls_ids.push(t);
                    }
                    Some((t_ix, link))
                }
                _ => None,
            };
            self.arcs[src].push(Arc {
                to: dst,
                lateral: false,
                tl,
            });
        }
        Ok(())
    }

    /// Lane changes: between sibling lanes of an edge (SUMO also changes
    /// lanes on multi-lane internal edges).
    fn add_lane_changes(&mut self, edge_lanes: &[Vec<usize>]) {
        for lanes in edge_lanes {
            for &a in lanes {
                for &b in lanes {
                    if a != b {
                        self.arcs[a].push(Arc {
                            to: b,
                            lateral: true,
                            tl: None,
                        });
                    }
                }
            }
        }
    }

    /// Number of lanes (incl. internal lanes).
    pub fn lane_count(&self) -> usize {
        self.lanes.len()
    }

    /// Ids of the traffic lights controlling connections.
    pub fn traffic_lights(&self) -> &[String] {
        &self.tls_ids
    }

    /// The road ahead of a vehicle on lane `lane` at `pos_m` (m from the
    /// lane's start) whose route continues with `next_edges`, over at least
    /// `reach_m` metres where the route allows: the lane's rest, then for
    /// each next edge the internal lanes of the junction and the lane of
    /// that edge reached with the fewest connections and lane changes (a
    /// lane change covers no distance). Offsets are along the lanes, as SUMO's
    /// odometer counts them. `None` if `lane` is not in the network.
    pub fn ahead(
        &self,
        lane: &str,
        pos_m: f64,
        next_edges: &[String],
        reach_m: f64,
    ) -> Option<RoadAhead> {
        let mut cur = *self.lane_ix.get(lane)?;
        let mut out = RoadAhead {
            speed_mps: Vec::new(),
            grade_rad: Vec::new(),
            covered_m: 0.0,
        };
        let first = &self.lanes[cur];
        let start = if pos_m.is_finite() {
            pos_m.clamp(0.0, first.length)
        } else {
            0.0
        };
        self.push_lane(cur, start, &mut out);
        for edge in next_edges {
            if out.covered_m >= reach_m {
                break;
            }
            let Some(targets) = self.edge_lanes.get(edge) else {
                break;
            };
            let Some(path) = self.path_to_any(cur, targets) else {
                break;
            };
            for (_, arc) in path {
                if !arc.lateral {
                    self.push_lane(arc.to, 0.0, &mut out);
                }
                cur = arc.to;
            }
        }
        Some(out)
    }

    /// Append lane `ix` from `start` (m along it) to the pieces.
    fn push_lane(&self, ix: usize, start: f64, out: &mut RoadAhead) {
        let lane = &self.lanes[ix];
        let base = out.covered_m;
        out.speed_mps.push((base, lane.speed));
        // the grade piece containing `start`, then those after it
        let from = lane
            .grade
            .iter()
            .rposition(|&(p, _)| p <= start)
            .unwrap_or(0);
        for (j, &(p, g)) in lane.grade.iter().enumerate().skip(from) {
            let off = if j == from { 0.0 } else { p - start };
            out.grade_rad.push((base + off, g));
        }
        out.covered_m = base + (lane.length - start).max(0.0);
    }

    /// Fewest-arc lane path from `from` to any lane of `targets`
    /// (excluding `from`), breadth first over the connections, only
    /// through the junction (internal lanes and lane changes).
    fn path_to_any(&self, from: usize, targets: &[usize]) -> Option<Vec<(usize, Arc)>> {
        // a junction is crossed in a handful of arcs; the bound keeps a
        // disconnected route from searching the whole network
        self.search(
            from,
            |x| targets.contains(&x),
            |to, arc| self.lanes[to].id.starts_with(':') || arc.lateral,
            5_000,
        )
    }

    /// Shortest lane path `from → to` (excluding `from`), as arcs.
    fn path(&self, from: usize, to: usize) -> Option<Vec<(usize, Arc)>> {
        // bound the search: 0.1 s records skip at most a few lanes
        self.search(from, |x| x == to, |_, _| true, 19_999)
    }

    /// Breadth-first lane search from `from` to the first lane for which
    /// `is_target` holds, continuing only through lanes (reached by an
    /// arc) that `expand` accepts, visiting at most `max_visits` lanes: the
    /// path as arcs (excluding `from`).
    fn search(
        &self,
        from: usize,
        is_target: impl Fn(usize) -> bool,
        expand: impl Fn(usize, &Arc) -> bool,
        max_visits: usize,
    ) -> Option<Vec<(usize, Arc)>> {
        if is_target(from) {
            return Some(Vec::new());
        }
        let mut prev: HashMap<usize, (usize, Arc)> = HashMap::new();
        let mut seen = vec![false; self.lanes.len()];
        seen[from] = true;
        let mut q = VecDeque::from([from]);
        let mut visits = 0usize;
        while let Some(x) = q.pop_front() {
            if visits == max_visits {
                return None;
            }
            visits += 1;
            for arc in &self.arcs[x] {
                if seen[arc.to] {
                    continue;
                }
                seen[arc.to] = true;
                prev.insert(arc.to, (x, *arc));
                if is_target(arc.to) {
                    let mut out = Vec::new();
                    let mut y = arc.to;
                    while y != from {
                        let (p, a) = prev[&y];
                        out.push((p, a));
                        y = p;
                    }
                    out.reverse();
                    return Some(out);
                }
                if expand(arc.to, arc) {
                    q.push_back(arc.to);
                }
            }
        }
        None
    }
}

/// One FCD record of the chosen vehicle.
#[derive(Debug, Clone)]
struct Record {
    time: f64,
    lane: String,
    pos: f64,
    speed: f64,
}

struct Fcd {
    records: Vec<Record>,
    end_time: f64,
    other_ids: Vec<String>,
    sumo_version: Option<String>,
    seed: Option<u64>,
}

/// Negative FCD speeds down to this magnitude (m/s) are SUMO's rounding of
/// a standstill and read as 0; below it the record is an error.
pub const FCD_SPEED_TOL: f64 = 1e-3;

fn read_fcd(path: &Path, vehicle: &str) -> Result<Fcd, ScenarioError> {
    let file = path.display().to_string();
    let mut records = Vec::new();
    let mut time = f64::NAN;
    let mut time_text = String::new();
    let mut other_ids: Vec<String> = Vec::new();
    let (mut version, mut seed) = (None, None);
    let target = vehicle.as_bytes();
    walk(
        path,
        &[b"fcd-export"],
        |e, _| {
            match e.name().as_ref() {
                b"timestep" => {
                    time_text = attr(e, b"time").unwrap_or_default();
                    time = num(&file, "<timestep>", "time", Some(time_text.clone()))?;
                }
                b"vehicle" => {
                    let mut id_match = false;
                    let (mut lane, mut pos, mut speed) = (None, None, None);
                    for a in e.attributes().with_checks(false).flatten() {
                        match a.key.as_ref() {
                            b"id" => {
                                if a.value.as_ref() == target {
                                    id_match = true;
                                } else {
                                    if other_ids.len() < 8 {
                                        let id = String::from_utf8_lossy(&a.value).into_owned();
                                        if !other_ids.contains(&id) {
                                            other_ids.push(id);
                                        }
                                    }
                                    return Ok(());
                                }
                            }
                            b"lane" => lane = Some(String::from_utf8_lossy(&a.value).into_owned()),
                            b"pos" => pos = Some(String::from_utf8_lossy(&a.value).into_owned()),
                            b"speed" => {
                                speed = Some(String::from_utf8_lossy(&a.value).into_owned())
                            }
                            _ => {}
                        }
                    }
                    if id_match {
                        let el =
                            format!("<timestep time=\"{time_text}\"> <vehicle id=\"{vehicle}\">");
                        let lane = lane.ok_or_else(|| {
                            ScenarioError::invalid(
                                &file,
                                &el,
                                "lane",
                                "the attribute (run SUMO with --fcd-output.attributes id,lane,pos,speed)",
                                "none",
                            )
                        })?;
                        let speed = num(&file, &el, "speed", speed)?;
                        // SUMO prints speeds rounded to its output precision;
                        // anything below −FCD_SPEED_TOL is not a rounding of 0.
                        if speed < -FCD_SPEED_TOL {
                            return Err(ScenarioError::invalid(
                                &file,
                                &el,
                                "speed",
                                format!("a speed ≥ 0 (≥ −{FCD_SPEED_TOL} m/s is read as 0)"),
                                format!("{speed}"),
                            ));
                        }
                        records.push(Record {
                            time,
                            lane,
                            pos: num(&file, &el, "pos", pos)?,
                            speed: speed.max(0.0),
                        });
                    }
                }
                _ => {}
            }
            Ok(())
        },
        |c| {
            if version.is_none() {
                if let Some(i) = c.find("Eclipse SUMO sumo ") {
                    version = c[i + 18..].split_whitespace().next().map(str::to_string);
                }
            }
            if seed.is_none() {
                if let Some(i) = c.find("<seed value=\"") {
                    seed = c[i + 13..].split('"').next().and_then(|s| s.parse().ok());
                }
            }
        },
    )?;
    Ok(Fcd {
        records,
        end_time: time,
        other_ids,
        sumo_version: version,
        seed,
    })
}

/// Per traffic light: (time, state string) records in time order.
fn read_tls(
    path: &Path,
    wanted: &[String],
) -> Result<HashMap<String, Vec<(f64, String)>>, ScenarioError> {
    let file = path.display().to_string();
    let mut out: HashMap<String, Vec<(f64, String)>> = HashMap::new();
    let mut count = 0usize;
    walk(
        path,
        &[b"tlsStates", b"tls-states"],
        |e, _| {
            if e.name().as_ref() == b"tlsState" {
                count += 1;
                let id = attr(e, b"id").ok_or_else(|| {
                    ScenarioError::invalid(
                        &file,
                        format!("<tlsState> #{count}"),
                        "id",
                        "the attribute (the traffic light's id)",
                        "none",
                    )
                })?;
                if !wanted.contains(&id) {
                    return Ok(());
                }
                let el = format!("<tlsState id=\"{id}\"> #{count}");
                let t = num(&file, &el, "time", attr(e, b"time"))?;
                let state = attr(e, b"state").ok_or_else(|| {
                    ScenarioError::invalid(&file, &el, "state", "the attribute", "none")
                })?;
                let v = out.entry(id).or_default();
                if let Some((tp, _)) = v.last() {
                    if t < *tp {
                        return Err(ScenarioError::invalid(
                            &file,
                            el,
                            "time",
                            format!("records in time order (≥ {tp})"),
                            format!("{t}"),
                        ));
                    }
                }
                v.push((t, state));
            }
            Ok(())
        },
        |_| {},
    )?;
    Ok(out)
}

fn link_state(c: u8) -> Option<SignalState> {
    match c {
        b'G' | b'g' | b'o' | b'O' => Some(SignalState::Green),
        b'y' | b'Y' => Some(SignalState::Yellow),
        b'r' | b'R' | b'u' | b's' => Some(SignalState::Red),
        _ => None,
    }
}

fn abbreviate(lanes: &[String]) -> String {
    if lanes.len() <= 6 {
        lanes.join(" → ")
    } else {
        format!(
            "{} → … ({} more) … → {}",
            lanes[..3].join(" → "),
            lanes.len() - 5,
            lanes[lanes.len() - 2..].join(" → ")
        )
    }
}

/// Import vehicle `vehicle` from a SUMO run. See the module docs.
///
/// Steps: read the network, read and check the vehicle's trajectory,
/// trace its route through the network (distance, speed limits, grade,
/// signalized crossings), read the crossings' signal timelines, and
/// assemble and validate the scenario.
pub fn import(
    net_path: &Path,
    fcd_path: &Path,
    tls_path: &Path,
    vehicle: &str,
    opts: &ImportOptions,
) -> Result<Scenario, ScenarioError> {
    let net = Network::read(net_path)?;
    import_on(&net, net_path, fcd_path, tls_path, vehicle, opts)
}

/// [`import`] on the network `net` already read from `net_path` (several
/// vehicles of one run read it once).
pub fn import_on(
    net: &Network,
    net_path: &Path,
    fcd_path: &Path,
    tls_path: &Path,
    vehicle: &str,
    opts: &ImportOptions,
) -> Result<Scenario, ScenarioError> {
    let fcd_file = fcd_path.display().to_string();
    let fcd = read_fcd(fcd_path, vehicle)?;
    let dt = check_trajectory(&fcd, &fcd_file, vehicle)?;
    let recs = &fcd.records;
    let route = trace_route(net, net_path, &fcd_file, vehicle, recs)?;
    let t0 = recs[0].time;
    let t_end = recs[recs.len() - 1].time;
    let cover_end = (t_end + opts.lookahead_s).min(fcd.end_time.max(t_end));
    let signals = signal_timelines(net, tls_path, &route.crossings, vehicle, t0, cover_end)?;
    let lead = lead_samples(recs, &route.distance_m, dt);
    let Route {
        lanes,
        speed_pairs,
        mut grade_pairs,
        ..
    } = route;
    grade_pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let sc = Scenario {
        name: opts
            .name
            .clone()
            .unwrap_or_else(|| format!("sumo-{vehicle}")),
        description: format!("SUMO vehicle {vehicle}"),
        reference_analog: None,
        metadata: Metadata {
            source: "sumo".into(),
            generator: opts.generator.clone(),
            sumo_version: opts.sumo_version.clone().or(fcd.sumo_version),
            seed: opts.seed.or(fcd.seed),
            vehicle_id: Some(vehicle.to_string()),
            time_offset_s: Some(t0),
            inputs: [net_path, fcd_path, tls_path]
                .iter()
                .map(|p| {
                    p.file_name()
                        .map(|f| f.to_string_lossy().into_owned())
                        .unwrap_or_default()
                })
                .collect(),
            notes: Some(format!(
                "route of {} lanes; first lane {}, last lane {}",
                lanes.len(),
                lanes[0],
                lanes[lanes.len() - 1]
            )),
        },
        lead,
        lead_length_m: opts.lead_length_m,
        signals,
        speed_limit: RouteProfile::from_pairs(speed_pairs),
        grade: RouteProfile::from_pairs(
            grade_pairs
                .into_iter()
                .map(|(p, g)| (p, (g * 1e6).round() / 1e6)),
        ),
    };
    sc.validate(&format!("import of `{vehicle}` from {fcd_file}"))?;
    Ok(sc)
}

/// The vehicle has at least two FCD records, evenly spaced; returns the
/// record period, s.
fn check_trajectory(fcd: &Fcd, fcd_file: &str, vehicle: &str) -> Result<f64, ScenarioError> {
    let recs = &fcd.records;
    if recs.is_empty() {
        let hint = if fcd.other_ids.is_empty() {
            " (the file has no vehicle records)".to_string()
        } else {
            format!("; ids in the file include: {}", fcd.other_ids.join(", "))
        };
        return Err(ScenarioError::UnknownVehicle {
            file: fcd_file.to_string(),
            vehicle: vehicle.to_string(),
            hint,
        });
    }
    if recs.len() < 2 {
        return Err(ScenarioError::Inconsistent {
            file: fcd_file.to_string(),
            message: format!("vehicle `{vehicle}` has a single FCD record; need a trajectory"),
        });
    }
    let dt = recs[1].time - recs[0].time;
    for w in recs.windows(2) {
        let step = w[1].time - w[0].time;
        if step.is_nan() || step <= 0.0 || (step - dt).abs() > 1e-6 * dt.max(1.0) + 1e-6 {
            return Err(ScenarioError::Inconsistent {
                file: fcd_file.to_string(),
                message: format!(
                    "vehicle `{vehicle}`: records not evenly spaced: step {step:.4} s from t = {} s to {} s (first step {dt:.4} s); \
                     the vehicle was teleported or the FCD period differs from the step length",
                    w[0].time, w[1].time
                ),
            });
        }
    }
    Ok(dt)
}

/// A signalized connection on the vehicle's route.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    /// Index of the traffic light in [`Network::traffic_lights`].
    tls: usize,
    /// The connection's index in the traffic light's state string.
    link: usize,
    /// Route distance of the stop line, m.
    stop_line_m: f64,
}

/// The vehicle's route through the network.
#[derive(Debug)]
struct Route {
    /// Lane ids in driving order (lane changes included).
    lanes: Vec<String>,
    /// Route distance of each FCD record, m (never decreasing).
    distance_m: Vec<f64>,
    /// (route distance m, speed limit m/s) at each lane start.
    speed_pairs: Vec<(f64, f64)>,
    /// (route distance m, grade rad) pieces, unsorted.
    grade_pairs: Vec<(f64, f64)>,
    /// Signalized connections passed, in route order.
    crossings: Vec<Crossing>,
}

/// Expand the vehicle's lane sequence into a connected lane path and
/// measure each record's route distance (the module docs say how). Fails
/// when a lane is unknown, two consecutive lanes are not connected, the
/// vehicle moves back by more than 5 cm, or the route has no signal.
fn trace_route(
    net: &Network,
    net_path: &Path,
    fcd_file: &str,
    vehicle: &str,
    recs: &[Record],
) -> Result<Route, ScenarioError> {
    let lane_of = |r: &Record| -> Result<usize, ScenarioError> {
        net.lane_ix
            .get(&r.lane)
            .copied()
            .ok_or_else(|| ScenarioError::Inconsistent {
                file: fcd_file.to_string(),
                message: format!(
                    "vehicle `{vehicle}` at t = {} s is on lane `{}`, which is not in the network {}",
                    r.time,
                    r.lane,
                    net_path.display()
                ),
            })
    };
    let mut cur = lane_of(&recs[0])?;
    let mut offset = 0.0;
    let mut route: Vec<String> = vec![net.lanes[cur].id.clone()];
    let mut speed_pairs = vec![(0.0, net.lanes[cur].speed)];
    let mut grade_pairs: Vec<(f64, f64)> =
        net.lanes[cur].grade.iter().map(|&(p, g)| (p, g)).collect();
    let mut crossings: Vec<Crossing> = Vec::new();
    let mut d = Vec::with_capacity(recs.len());
    for r in recs {
        let lane = lane_of(r)?;
        if lane != cur {
            let path = net.path(cur, lane).ok_or_else(|| ScenarioError::Inconsistent {
                file: fcd_file.to_string(),
                message: format!(
                    "vehicle `{vehicle}` moves from lane `{}` to lane `{}` at t = {} s, but the network {} does not connect them",
                    net.lanes[cur].id,
                    r.lane,
                    r.time,
                    net_path.display()
                ),
            })?;
            for (from, arc) in path {
                if !arc.lateral {
                    let stop = offset + net.lanes[from].length;
                    if let Some((tls, link)) = arc.tl {
                        crossings.push(Crossing {
                            tls,
                            link,
                            stop_line_m: stop - net.lanes[from].stop_offset,
                        });
                    }
                    offset = stop;
                    let l = &net.lanes[arc.to];
                    speed_pairs.push((offset, l.speed));
                    grade_pairs.extend(l.grade.iter().map(|&(p, g)| (offset + p, g)));
                }
                route.push(net.lanes[arc.to].id.clone());
            }
            cur = lane;
        }
        let mut x = offset + r.pos;
        if let Some(&prev) = d.last() {
            if x < prev {
                if prev - x > 0.05 {
                    return Err(ScenarioError::Inconsistent {
                        file: fcd_file.to_string(),
                        message: format!(
                            "vehicle `{vehicle}` moves back {:.3} m along its route at t = {} s (lane `{}`, pos {}); lane lengths in the network do not match the FCD",
                            prev - x,
                            r.time,
                            r.lane,
                            r.pos
                        ),
                    });
                }
                x = prev; // rounding of lane lengths and positions (< 5 cm)
            }
        }
        d.push(x);
    }
    if crossings.is_empty() {
        return Err(ScenarioError::NoSignal {
            vehicle: vehicle.to_string(),
            route: abbreviate(&route),
        });
    }
    Ok(Route {
        lanes: route,
        distance_m: d,
        speed_pairs,
        grade_pairs,
        crossings,
    })
}

/// The timeline of each crossing's signal from the traffic-light log,
/// rebased to `t0` and covering [t0, `cover_end`] (SUMO times, s).
fn signal_timelines(
    net: &Network,
    tls_path: &Path,
    crossings: &[Crossing],
    vehicle: &str,
    t0: f64,
    cover_end: f64,
) -> Result<Vec<Signal>, ScenarioError> {
    let wanted: Vec<String> = crossings
        .iter()
        .map(|c| net.tls_ids[c.tls].clone())
        .collect();
    let tls_file = tls_path.display().to_string();
    let logs = read_tls(tls_path, &wanted)?;
    let mut signals = Vec::new();
    for c in crossings {
        let (link, stop) = (c.link, c.stop_line_m);
        let tid = &net.tls_ids[c.tls];
        let log = logs.get(tid).filter(|v| !v.is_empty()).ok_or_else(|| ScenarioError::Inconsistent {
            file: tls_file.clone(),
            message: format!(
                "no <tlsState> records for traffic light `{tid}`, which vehicle `{vehicle}` passes \
                 (add <timedEvent type=\"SaveTLSSwitchStates\" source=\"{tid}\" dest=...> to the run)"
            ),
        })?;
        if log[0].0 > t0 + 1e-9 {
            return Err(ScenarioError::Inconsistent {
                file: tls_file.clone(),
                message: format!(
                    "traffic light `{tid}`: first record at t = {} s, after the vehicle's first FCD record at t = {t0} s; the state at the trip start is unknown",
                    log[0].0
                ),
            });
        }
        let intervals = link_intervals(log, tid, link, &tls_file, t0, cover_end)?;
        signals.push(Signal {
            id: format!("{tid}:{link}"),
            stop_line_m: stop,
            intervals,
        });
    }
    Ok(signals)
}

/// The states of link `link` of traffic light `tid` over its `log` of
/// (time s, state string) records, merged into intervals rebased to `t0`
/// and clipped to [t0, `cover_end`].
fn link_intervals(
    log: &[(f64, String)],
    tid: &str,
    link: usize,
    tls_file: &str,
    t0: f64,
    cover_end: f64,
) -> Result<Vec<SignalInterval>, ScenarioError> {
    let mut intervals: Vec<SignalInterval> = Vec::new();
    for (j, (t, state)) in log.iter().enumerate() {
        let next = log.get(j + 1).map(|x| x.0).unwrap_or(f64::INFINITY);
        let (a, b) = (t.max(t0), next.min(cover_end));
        let c = state.as_bytes().get(link).copied().ok_or_else(|| ScenarioError::Inconsistent {
            file: tls_file.to_string(),
            message: format!(
                "traffic light `{tid}` at t = {t} s: state \"{state}\" has {} links, but the network's connection uses linkIndex {link}",
                state.len()
            ),
        })?;
        let st = link_state(c).ok_or_else(|| {
            ScenarioError::invalid(
                tls_file,
                format!("<tlsState id=\"{tid}\" time=\"{t}\">"),
                "state",
                "SUMO link states (GgyYrRuosO)",
                format!("{:?} at index {link}", c as char),
            )
        })?;
        if b <= a {
            continue;
        }
        match intervals.last_mut() {
            Some(last) if last.state == st => last.end_s = b - t0,
            _ => intervals.push(SignalInterval {
                start_s: a - t0,
                end_s: b - t0,
                state: st,
            }),
        }
    }
    Ok(intervals)
}

/// The lead's samples: time rebased to the first record (rounded to 1 µs),
/// route distance `d`, speed (negative rounding clipped to 0), and the
/// forward difference of speed over the period `dt` as acceleration.
fn lead_samples(recs: &[Record], d: &[f64], dt: f64) -> Vec<LeadSample> {
    let t0 = recs[0].time;
    let n = recs.len();
    (0..n)
        .map(|k| LeadSample {
            t: ((recs[k].time - t0) * 1e6).round() / 1e6,
            d: d[k],
            v: recs[k].speed.max(0.0),
            a: if k + 1 < n {
                (recs[k + 1].speed.max(0.0) - recs[k].speed.max(0.0)) / dt
            } else {
                0.0
            },
        })
        .collect()
}
