//! A small TraCI client (SUMO's Traffic Control Interface, TCP).
//!
//! Covers what the co-simulation needs and nothing more: the version
//! handshake, simulation steps, close, typed "get" queries of vehicles,
//! the simulation, traffic lights and lanes, the speed and speed-mode
//! setters, and saving/loading the simulation state. Queries can be
//! batched ([`Batch`]): many commands in one message, one round trip.
//! Checked against SUMO 1.28 (TraCI API version 22) by the tests in
//! `tests/cosim_traci.rs`, which run the real `sumo` binary.

pub mod wire;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};
use wire::{frame_command, tag, Reader, Writer};

/// Command and variable ids (SUMO's `TraCIConstants.h`).
pub mod id {
    /// Version handshake.
    pub const CMD_GETVERSION: u8 = 0x00;
    /// Simulation step.
    pub const CMD_SIMSTEP: u8 = 0x02;
    /// Close the connection (SUMO ends).
    pub const CMD_CLOSE: u8 = 0x7F;
    /// Get traffic-light variable.
    pub const GET_TL: u8 = 0xa2;
    /// Get lane variable.
    pub const GET_LANE: u8 = 0xa3;
    /// Get vehicle variable.
    pub const GET_VEHICLE: u8 = 0xa4;
    /// Get simulation variable.
    pub const GET_SIM: u8 = 0xab;
    /// Set vehicle variable.
    pub const SET_VEHICLE: u8 = 0xc4;
    /// Set simulation variable.
    pub const SET_SIM: u8 = 0xcb;

    /// List of ids.
    pub const ID_LIST: u8 = 0x00;
    /// Slope at the vehicle's position, degrees.
    pub const VAR_SLOPE: u8 = 0x36;
    /// The conflicts at the junctions ahead of a vehicle within a distance
    /// (m, a typed double): [`super::JunctionFoe`] per foe and conflict.
    pub const VAR_FOES: u8 = 0x37;
    /// Speed, m/s.
    pub const VAR_SPEED: u8 = 0x40;
    /// Lane / vehicle maximum speed, m/s.
    pub const VAR_MAXSPEED: u8 = 0x41;
    /// Length, m.
    pub const VAR_LENGTH: u8 = 0x44;
    /// Vehicle class.
    pub const VAR_VEHICLECLASS: u8 = 0x49;
    /// Minimum gap, m.
    pub const VAR_MINGAP: u8 = 0x4c;
    /// Lane shape.
    pub const VAR_SHAPE: u8 = 0x4e;
    /// Vehicle type id.
    pub const VAR_TYPE: u8 = 0x4f;
    /// Maximum acceleration (the type's `accel`), m/s².
    pub const VAR_ACCEL: u8 = 0x46;
    /// Comfortable deceleration (the type's `decel`), m/s².
    pub const VAR_DECEL: u8 = 0x47;
    /// Emergency deceleration (the type's `emergencyDecel`), m/s².
    pub const VAR_EMERGENCY_DECEL: u8 = 0x7b;
    /// Edge id.
    pub const VAR_ROAD_ID: u8 = 0x50;
    /// Lane id.
    pub const VAR_LANE_ID: u8 = 0x51;
    /// Route id.
    pub const VAR_ROUTE_ID: u8 = 0x53;
    /// Route edges.
    pub const VAR_EDGES: u8 = 0x54;
    /// Position on the lane (front bumper), m.
    pub const VAR_LANEPOSITION: u8 = 0x56;
    /// Simulation time, s.
    pub const VAR_TIME: u8 = 0x66;
    /// Leader (with a look-ahead distance parameter).
    pub const VAR_LEADER: u8 = 0x68;
    /// Index of the current edge in the route.
    pub const VAR_ROUTE_INDEX: u8 = 0x69;
    /// Traffic lights ahead on the route.
    pub const VAR_NEXT_TLS: u8 = 0x70;
    /// Acceleration over the last step, m/s².
    pub const VAR_ACCELERATION: u8 = 0x72;
    /// Vehicles departed in the last step.
    pub const VAR_DEPARTED_VEHICLES_IDS: u8 = 0x74;
    /// Vehicles starting a teleport in the last step.
    pub const VAR_TELEPORT_STARTING_VEHICLES_IDS: u8 = 0x76;
    /// Vehicles arrived in the last step.
    pub const VAR_ARRIVED_VEHICLES_IDS: u8 = 0x7a;
    /// Vehicles still expected (running + waiting to depart).
    pub const VAR_MIN_EXPECTED_VEHICLES: u8 = 0x7d;
    /// Vehicles involved in a collision in the last step.
    pub const VAR_COLLIDING_VEHICLES_IDS: u8 = 0x81;
    /// Odometer, m.
    pub const VAR_DISTANCE: u8 = 0x84;
    /// Vehicles braking harder than their decel in the last step.
    pub const VAR_EMERGENCYSTOPPING_VEHICLES_IDS: u8 = 0x8a;
    /// Save the state (simulation set).
    pub const CMD_SAVE_SIMSTATE: u8 = 0x95;
    /// Load a saved state (simulation set).
    pub const CMD_LOAD_SIMSTATE: u8 = 0x96;
    /// Speed mode bit field.
    pub const VAR_SPEEDSETMODE: u8 = 0xb3;
    /// Speed allowed on the current lane for this vehicle, m/s.
    pub const VAR_ALLOWED_SPEED: u8 = 0xb7;
    /// Lane-change state towards a direction (vehicle get with an integer
    /// parameter: +1 left, −1 right): the lane-change model's wish and
    /// what blocks it (bit set), before and after TraCI's requests.
    pub const CMD_CHANGELANE: u8 = 0x13;
    /// The neighbours on an adjacent lane (vehicle get with a ubyte mode:
    /// bit 0 right (else left), bit 1 leaders (else followers), bit 2 only
    /// those blocking a lane change).
    pub const VAR_NEIGHBORS: u8 = 0xbf;

    /// Red-yellow-green state string.
    pub const TL_RED_YELLOW_GREEN_STATE: u8 = 0x20;
    /// Current phase index.
    pub const TL_CURRENT_PHASE: u8 = 0x28;
    /// Current program id.
    pub const TL_CURRENT_PROGRAM: u8 = 0x29;
    /// Complete program definitions.
    pub const TL_COMPLETE_DEFINITION_RYG: u8 = 0x2b;
    /// The lanes of each link of a light: (incoming, outgoing, via) per
    /// link, by link index.
    pub const TL_CONTROLLED_LINKS: u8 = 0x27;
    /// Lane variable: the ids of the vehicles on it in the last step.
    pub const LAST_STEP_VEHICLE_ID_LIST: u8 = 0x12;
    /// Lane variable: the links leaving it (lane, via lane, priority, …).
    pub const LANE_LINKS: u8 = 0x33;
    /// Absolute time of the next scheduled switch, s.
    pub const TL_NEXT_SWITCH: u8 = 0x2d;
    /// Time the current phase has been active, s.
    pub const TL_SPENT_DURATION: u8 = 0x38;
    /// A generic parameter of an object (the key is a typed string).
    pub const VAR_PARAMETER: u8 = 0x7e;
}

/// An error of the TraCI connection.
#[derive(Debug, thiserror::Error)]
pub enum TraciError {
    /// The socket failed (SUMO exited or closed the connection).
    #[error("TraCI connection: {0}")]
    Io(#[from] std::io::Error),
    /// SUMO did not answer within the connection's read timeout.
    #[error("SUMO did not answer within {after_s} s (the TraCI read timeout): it is stuck or the machine is overloaded")]
    Timeout {
        /// The read timeout, s.
        after_s: f64,
    },
    /// SUMO sent something this client does not understand.
    #[error("TraCI protocol: {0}")]
    Protocol(String),
    /// SUMO refused a command.
    #[error("SUMO refused command 0x{command:02x} (variable 0x{variable:02x}, object `{object}`): {message}")]
    Refused {
        /// Command id.
        command: u8,
        /// Variable id.
        variable: u8,
        /// Object id.
        object: String,
        /// SUMO's description.
        message: String,
    },
}

/// One command of a batch.
#[derive(Debug, Clone)]
struct Cmd {
    id: u8,
    var: u8,
    object: String,
    content: Vec<u8>,
}

/// Several commands sent in one message (one round trip).
#[derive(Debug, Default, Clone)]
pub struct Batch {
    cmds: Vec<Cmd>,
}

impl Batch {
    /// An empty batch.
    pub fn new() -> Self {
        Self::default()
    }
    /// Number of commands.
    pub fn len(&self) -> usize {
        self.cmds.len()
    }
    /// Whether the batch is empty.
    pub fn is_empty(&self) -> bool {
        self.cmds.is_empty()
    }
    /// A get command of domain `cmd` (e.g. [`id::GET_VEHICLE`]) for
    /// variable `var` of `object`, with optional typed parameters.
    pub fn get(&mut self, cmd: u8, var: u8, object: &str, params: Option<&Writer>) -> usize {
        self.var_cmd(cmd, var, object, params)
    }
    /// A set command; `value` is the typed value.
    pub fn set(&mut self, cmd: u8, var: u8, object: &str, value: &Writer) -> usize {
        self.var_cmd(cmd, var, object, Some(value))
    }
    fn var_cmd(&mut self, cmd: u8, var: u8, object: &str, params: Option<&Writer>) -> usize {
        let mut w = Writer::default();
        w.u8(var).string(object);
        if let Some(p) = params {
            w.buf.extend_from_slice(&p.buf);
        }
        self.cmds.push(Cmd {
            id: cmd,
            var,
            object: object.to_string(),
            content: w.buf,
        });
        self.cmds.len() - 1
    }
}

/// The answers of a batch: for each command, the typed value of its
/// response (empty for set commands).
#[derive(Debug, Default)]
pub struct Answers {
    buf: Vec<u8>,
    /// (start, end) of each command's typed value in `buf`.
    spans: Vec<(usize, usize)>,
}

impl Answers {
    /// A reader over the typed value of command `i`.
    pub fn value(&self, i: usize) -> Reader<'_> {
        let (a, b) = self.spans[i];
        Reader::new(&self.buf[a..b])
    }
    /// Command `i`'s value as a double.
    pub fn f64(&self, i: usize) -> Result<f64, TraciError> {
        self.value(i).typed_f64()
    }
    /// Command `i`'s value as an integer.
    pub fn i32(&self, i: usize) -> Result<i32, TraciError> {
        self.value(i).typed_i32()
    }
    /// Command `i`'s value as a string.
    pub fn string(&self, i: usize) -> Result<String, TraciError> {
        self.value(i).typed_string()
    }
    /// Command `i`'s value as a string list.
    pub fn string_list(&self, i: usize) -> Result<Vec<String>, TraciError> {
        self.value(i).typed_string_list()
    }
}

/// A traffic light ahead of a vehicle on its route.
#[derive(Debug, Clone, PartialEq)]
pub struct NextTls {
    /// Traffic light id.
    pub tls_id: String,
    /// Index of the vehicle's link in the state string.
    pub link_index: usize,
    /// Distance from the vehicle's front bumper to the stop line, m.
    pub distance_m: f64,
    /// Current state character of the link (`G g y r …`).
    pub state: char,
}

/// A conflict at a junction ahead of a vehicle (SUMO's
/// `vehicle.getJunctionFoes`): a foe vehicle approaching, or inside the
/// junction on, an internal lane that crosses or merges with the
/// vehicle's own internal lane.
#[derive(Debug, Clone, PartialEq)]
pub struct JunctionFoe {
    /// The foe vehicle's id.
    pub foe_id: String,
    /// Distance from the vehicle's front to the conflict point, m.
    pub ego_dist_m: f64,
    /// Distance from the foe's front to the conflict point, m (negative:
    /// past it).
    pub foe_dist_m: f64,
    /// Distance from the vehicle's front to the far side of the conflict
    /// area, m.
    pub ego_exit_dist_m: f64,
    /// Distance from the foe's front to the far side of the conflict area,
    /// m (negative: its front has left it).
    pub foe_exit_dist_m: f64,
    /// The vehicle's internal lane of the conflict.
    pub ego_lane: String,
    /// The foe's internal lane of the conflict.
    pub foe_lane: String,
    /// Whether the junction's logic has the vehicle's link yield to the
    /// foe's.
    pub ego_response: bool,
    /// Whether the foe's link yields to the vehicle's.
    pub foe_response: bool,
}

/// A phase of a traffic-light program.
#[derive(Debug, Clone, PartialEq)]
pub struct Phase {
    /// Duration, s (for actuated phases: the initial duration).
    pub duration_s: f64,
    /// Red-yellow-green state, one character per link.
    pub state: String,
    /// Minimum duration, s.
    pub min_dur_s: f64,
    /// Maximum duration, s.
    pub max_dur_s: f64,
    /// Successor phase indices (empty = the next one).
    pub next: Vec<usize>,
}

/// A traffic-light program (SUMO "logic").
#[derive(Debug, Clone, PartialEq)]
pub struct Logic {
    /// Program id.
    pub program_id: String,
    /// SUMO's logic type (0 static, 3 actuated, 4 NEMA, 5 delay-based, …).
    pub kind: i32,
    /// Phase index at the time of the query.
    pub current_phase: usize,
    /// Phases.
    pub phases: Vec<Phase>,
}

/// A TraCI connection to a running SUMO.
#[derive(Debug)]
pub struct Connection {
    stream: TcpStream,
    /// Round trips made so far (for the overhead measurements).
    pub round_trips: u64,
}

impl Connection {
    /// Connect to SUMO on `127.0.0.1:port`, retrying until `timeout`
    /// (SUMO opens the port some time after it starts).
    pub fn connect(port: u16, timeout: Duration) -> Result<Self, TraciError> {
        let start = Instant::now();
        loop {
            match TcpStream::connect(("127.0.0.1", port)) {
                Ok(stream) => {
                    stream.set_nodelay(true)?;
                    return Ok(Self {
                        stream,
                        round_trips: 0,
                    });
                }
                Err(e) if start.elapsed() < timeout => {
                    let _ = e;
                    std::thread::sleep(Duration::from_millis(20));
                }
                Err(e) => return Err(TraciError::Io(e)),
            }
        }
    }

    /// Limit how long a reply may take (SUMO stuck or gone).
    pub fn set_timeout(&self, t: Option<Duration>) -> Result<(), TraciError> {
        self.stream.set_read_timeout(t)?;
        Ok(())
    }

    fn send(&mut self, body: &[u8]) -> Result<Vec<u8>, TraciError> {
        let mut msg = Vec::with_capacity(body.len() + 4);
        msg.extend_from_slice(&((body.len() + 4) as i32).to_be_bytes());
        msg.extend_from_slice(body);
        self.stream.write_all(&msg)?;
        let timed_out = |e: std::io::Error, stream: &TcpStream| match e.kind() {
            std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut => TraciError::Timeout {
                after_s: stream
                    .read_timeout()
                    .ok()
                    .flatten()
                    .map_or(f64::NAN, |d| d.as_secs_f64()),
            },
            _ => TraciError::Io(e),
        };
        let mut len = [0u8; 4];
        self.stream
            .read_exact(&mut len)
            .map_err(|e| timed_out(e, &self.stream))?;
        let n = i32::from_be_bytes(len);
        if n < 4 {
            return Err(TraciError::Protocol(format!("message length {n} < 4")));
        }
        let mut buf = vec![0u8; n as usize - 4];
        self.stream
            .read_exact(&mut buf)
            .map_err(|e| timed_out(e, &self.stream))?;
        self.round_trips += 1;
        Ok(buf)
    }

    /// Read a status response for command `cmd`.
    fn status(r: &mut Reader<'_>, c: &Cmd) -> Result<(), TraciError> {
        let len = r.command_length()?;
        let start = r.pos();
        let got = r.u8()?;
        let result = r.u8()?;
        let message = r.string()?;
        r.seek(start + len)?;
        if got != c.id {
            return Err(TraciError::Protocol(format!(
                "status for command 0x{got:02x}, expected 0x{:02x}",
                c.id
            )));
        }
        if result != 0 {
            return Err(TraciError::Refused {
                command: c.id,
                variable: c.var,
                object: c.object.clone(),
                message,
            });
        }
        Ok(())
    }

    /// Send a batch; returns each command's typed value. An empty batch
    /// sends nothing (SUMO answers a message without commands with nothing,
    /// so waiting for its answer would never end).
    pub fn run(&mut self, batch: &Batch) -> Result<Answers, TraciError> {
        if batch.cmds.is_empty() {
            return Ok(Answers {
                buf: Vec::new(),
                spans: Vec::new(),
            });
        }
        let mut body = Vec::new();
        for c in &batch.cmds {
            frame_command(&mut body, c.id, &c.content);
        }
        let buf = self.send(&body)?;
        let mut spans = Vec::with_capacity(batch.cmds.len());
        let mut r = Reader::new(&buf);
        for c in &batch.cmds {
            Self::status(&mut r, c)?;
            if (0xa0..=0xaf).contains(&c.id) {
                let len = r.command_length()?;
                let start = r.pos();
                let resp = r.u8()?;
                let var = r.u8()?;
                let obj = r.string()?;
                if resp != c.id + 0x10 || var != c.var || obj != c.object {
                    return Err(TraciError::Protocol(format!(
                        "response 0x{resp:02x}/0x{var:02x}/`{obj}` to 0x{:02x}/0x{:02x}/`{}`",
                        c.id, c.var, c.object
                    )));
                }
                spans.push((r.pos(), start + len));
                r.seek(start + len)?;
            } else {
                spans.push((r.pos(), r.pos()));
            }
        }
        Ok(Answers { buf, spans })
    }

    fn one(
        &mut self,
        cmd: u8,
        var: u8,
        object: &str,
        params: Option<&Writer>,
    ) -> Result<Answers, TraciError> {
        let mut b = Batch::new();
        b.get(cmd, var, object, params);
        self.run(&b)
    }

    /// TraCI API version and SUMO's identification string.
    pub fn version(&mut self) -> Result<(i32, String), TraciError> {
        let mut body = Vec::new();
        frame_command(&mut body, id::CMD_GETVERSION, &[]);
        let buf = self.send(&body)?;
        let mut r = Reader::new(&buf);
        let c = Cmd {
            id: id::CMD_GETVERSION,
            var: 0,
            object: String::new(),
            content: Vec::new(),
        };
        Self::status(&mut r, &c)?;
        r.command_length()?;
        let got = r.u8()?;
        if got != id::CMD_GETVERSION {
            return Err(TraciError::Protocol(format!("version answer 0x{got:02x}")));
        }
        Ok((r.i32()?, r.string()?))
    }

    /// Advance the simulation by one step (`target_s` = 0) or up to
    /// `target_s`.
    pub fn step(&mut self, target_s: f64) -> Result<(), TraciError> {
        let mut w = Writer::default();
        w.f64(target_s);
        let mut body = Vec::new();
        frame_command(&mut body, id::CMD_SIMSTEP, &w.buf);
        let buf = self.send(&body)?;
        let mut r = Reader::new(&buf);
        let c = Cmd {
            id: id::CMD_SIMSTEP,
            var: 0,
            object: String::new(),
            content: Vec::new(),
        };
        Self::status(&mut r, &c)?;
        let subs = r.i32()?;
        if subs != 0 {
            return Err(TraciError::Protocol(format!(
                "{subs} subscription results, but this client subscribes to nothing"
            )));
        }
        Ok(())
    }

    /// Close the connection; SUMO writes its outputs and exits.
    pub fn close(&mut self) -> Result<(), TraciError> {
        let mut body = Vec::new();
        frame_command(&mut body, id::CMD_CLOSE, &[]);
        let buf = self.send(&body)?;
        let mut r = Reader::new(&buf);
        let c = Cmd {
            id: id::CMD_CLOSE,
            var: 0,
            object: String::new(),
            content: Vec::new(),
        };
        Self::status(&mut r, &c)
    }

    /// A double-valued get.
    pub fn get_f64(&mut self, cmd: u8, var: u8, object: &str) -> Result<f64, TraciError> {
        self.one(cmd, var, object, None)?.f64(0)
    }
    /// An integer-valued get.
    pub fn get_i32(&mut self, cmd: u8, var: u8, object: &str) -> Result<i32, TraciError> {
        self.one(cmd, var, object, None)?.i32(0)
    }
    /// A string-valued get.
    pub fn get_string(&mut self, cmd: u8, var: u8, object: &str) -> Result<String, TraciError> {
        self.one(cmd, var, object, None)?.string(0)
    }
    /// A string-list-valued get.
    pub fn get_string_list(
        &mut self,
        cmd: u8,
        var: u8,
        object: &str,
    ) -> Result<Vec<String>, TraciError> {
        self.one(cmd, var, object, None)?.string_list(0)
    }

    /// Simulation time, s.
    pub fn time(&mut self) -> Result<f64, TraciError> {
        self.get_f64(id::GET_SIM, id::VAR_TIME, "")
    }

    /// The leader of `vehicle` within `look_ahead_m`: (id, distance from
    /// the vehicle's front bumper plus its minGap to the leader's rear
    /// bumper, m), or `None` when there is none.
    pub fn leader(
        &mut self,
        vehicle: &str,
        look_ahead_m: f64,
    ) -> Result<Option<(String, f64)>, TraciError> {
        let mut p = Writer::default();
        p.typed_f64(look_ahead_m);
        let a = self.one(id::GET_VEHICLE, id::VAR_LEADER, vehicle, Some(&p))?;
        decode_leader(&mut a.value(0))
    }

    /// The traffic lights ahead of `vehicle` on its route.
    pub fn next_tls(&mut self, vehicle: &str) -> Result<Vec<NextTls>, TraciError> {
        let a = self.one(id::GET_VEHICLE, id::VAR_NEXT_TLS, vehicle, None)?;
        decode_next_tls(&mut a.value(0))
    }

    /// The conflicts at the junctions ahead of `vehicle` within
    /// `dist_m` (m; 0: SUMO's default, its braking distance plus minGap).
    pub fn junction_foes(
        &mut self,
        vehicle: &str,
        dist_m: f64,
    ) -> Result<Vec<JunctionFoe>, TraciError> {
        let mut p = Writer::default();
        p.typed_f64(dist_m);
        let a = self.one(id::GET_VEHICLE, id::VAR_FOES, vehicle, Some(&p))?;
        decode_junction_foes(&mut a.value(0))
    }

    /// Set the speed of `vehicle` for the next step, m/s (negative: give
    /// control back to SUMO).
    pub fn set_speed(&mut self, vehicle: &str, v_mps: f64) -> Result<(), TraciError> {
        let mut b = Batch::new();
        let mut w = Writer::default();
        w.typed_f64(v_mps);
        b.set(id::SET_VEHICLE, id::VAR_SPEED, vehicle, &w);
        self.run(&b).map(|_| ())
    }

    /// Set the speed mode bit field of `vehicle` (0: no checks at all,
    /// the set speed is followed exactly; 31: SUMO's default).
    pub fn set_speed_mode(&mut self, vehicle: &str, mode: i32) -> Result<(), TraciError> {
        let mut b = Batch::new();
        let mut w = Writer::default();
        w.typed_i32(mode);
        b.set(id::SET_VEHICLE, id::VAR_SPEEDSETMODE, vehicle, &w);
        self.run(&b).map(|_| ())
    }

    /// The programs of traffic light `tls`.
    pub fn tls_programs(&mut self, tls: &str) -> Result<Vec<Logic>, TraciError> {
        let a = self.one(id::GET_TL, id::TL_COMPLETE_DEFINITION_RYG, tls, None)?;
        decode_logics(&mut a.value(0))
    }

    /// Save the simulation state to `path` (SUMO state XML).
    pub fn save_state(&mut self, path: &str) -> Result<(), TraciError> {
        let mut b = Batch::new();
        let mut w = Writer::default();
        w.typed_string(path);
        b.set(id::SET_SIM, id::CMD_SAVE_SIMSTATE, "", &w);
        self.run(&b).map(|_| ())
    }

    /// Load a state saved with [`Connection::save_state`].
    pub fn load_state(&mut self, path: &str) -> Result<(), TraciError> {
        let mut b = Batch::new();
        let mut w = Writer::default();
        w.typed_string(path);
        b.set(id::SET_SIM, id::CMD_LOAD_SIMSTATE, "", &w);
        self.run(&b).map(|_| ())
    }

    /// A lane's shape: (x, y) points, m.
    pub fn lane_shape(&mut self, lane: &str) -> Result<Vec<(f64, f64)>, TraciError> {
        let a = self.one(id::GET_LANE, id::VAR_SHAPE, lane, None)?;
        let mut r = a.value(0);
        r.expect_tag(tag::POLYGON)?;
        let n = r.u8()? as usize;
        (0..n).map(|_| Ok((r.f64()?, r.f64()?))).collect()
    }
}

/// Decode a `VAR_LEADER` value.
pub fn decode_leader(r: &mut Reader<'_>) -> Result<Option<(String, f64)>, TraciError> {
    let n = r.compound()?;
    if n != 2 {
        return Err(TraciError::Protocol(format!(
            "leader compound of {n} items"
        )));
    }
    let id = r.typed_string()?;
    let d = r.typed_f64()?;
    Ok((!id.is_empty()).then_some((id, d)))
}

/// Decode a `CMD_CHANGELANE` value: the lane-change model's state and the
/// state after TraCI's requests (bit sets, SUMO's `LCA_*`).
pub fn decode_lane_change_state(r: &mut Reader<'_>) -> Result<(i32, i32), TraciError> {
    let n = r.compound()?;
    if n != 2 {
        return Err(TraciError::Protocol(format!(
            "lane-change state compound of {n} items"
        )));
    }
    Ok((r.typed_i32()?, r.typed_i32()?))
}

/// Decode a `VAR_NEIGHBORS` value: (vehicle, distance m) pairs. The
/// distance is, for a leader, from the ego's front plus its minimum gap to
/// the leader's rear; for a follower, from the follower's front plus its
/// minimum gap to the ego's rear (negative when they overlap).
pub fn decode_neighbors(r: &mut Reader<'_>) -> Result<Vec<(String, f64)>, TraciError> {
    let n = r.compound()?;
    let mut out = Vec::with_capacity(n.min(16));
    for _ in 0..n {
        let id = r.string()?;
        let d = r.f64()?;
        out.push((id, d));
    }
    Ok(out)
}

/// Decode a `VAR_NEXT_TLS` value.
pub fn decode_next_tls(r: &mut Reader<'_>) -> Result<Vec<NextTls>, TraciError> {
    r.compound()?;
    let n = r.typed_count()?;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let tls_id = r.typed_string()?;
        let link = r.typed_i32()?;
        let distance_m = r.typed_f64()?;
        // the state character is a typed (signed or unsigned) byte
        let t = r.u8()?;
        if t != tag::BYTE && t != tag::UBYTE {
            return Err(TraciError::Protocol(format!(
                "next TLS state tag 0x{t:02x}"
            )));
        }
        let state = r.u8()? as char;
        out.push(NextTls {
            tls_id,
            link_index: usize::try_from(link)
                .map_err(|_| TraciError::Protocol(format!("link index {link}")))?,
            distance_m,
            state,
        });
    }
    Ok(out)
}

/// The lanes of one link of a traffic light (SUMO's
/// `trafficlight.getControlledLinks`).
#[derive(Debug, Clone, PartialEq)]
pub struct ControlledLink {
    /// The incoming lane.
    pub from_lane: String,
    /// The outgoing lane.
    pub to_lane: String,
    /// The internal lane across the junction (empty without one).
    pub via_lane: String,
}

/// Decode a `TL_CONTROLLED_LINKS` value: the links of each link index.
pub fn decode_controlled_links(r: &mut Reader<'_>) -> Result<Vec<Vec<ControlledLink>>, TraciError> {
    r.compound()?;
    let n = r.typed_count()?;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let m = r.typed_count()?;
        let mut links = Vec::with_capacity(m);
        for _ in 0..m {
            let lanes = r.typed_string_list()?;
            let [from_lane, to_lane, via_lane] = <[String; 3]>::try_from(lanes).map_err(|l| {
                TraciError::Protocol(format!("controlled link of {} lanes, expected 3", l.len()))
            })?;
            links.push(ControlledLink {
                from_lane,
                to_lane,
                via_lane,
            });
        }
        out.push(links);
    }
    Ok(out)
}

/// A link leaving a lane (SUMO's `lane.getLinks`): the lane it leads to
/// and the internal lane it crosses by (empty without one).
#[derive(Debug, Clone, PartialEq)]
pub struct LaneLink {
    /// The lane the link leads to.
    pub lane: String,
    /// The internal lane of the link (empty without one).
    pub via_lane: String,
    /// SUMO's link state character (`M`, `m`, `G`, …).
    pub state: String,
}

/// Decode a `LANE_LINKS` value.
pub fn decode_lane_links(r: &mut Reader<'_>) -> Result<Vec<LaneLink>, TraciError> {
    r.compound()?;
    let n = r.typed_count()?;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let lane = r.typed_string()?;
        let via_lane = r.typed_string()?;
        let _priority = r.typed_u8()?;
        let _open = r.typed_u8()?;
        let _foe = r.typed_u8()?;
        let state = r.typed_string()?;
        let _direction = r.typed_string()?;
        let _length = r.typed_f64()?;
        out.push(LaneLink {
            lane,
            via_lane,
            state,
        });
    }
    Ok(out)
}

/// Decode a `VAR_FOES` value.
pub fn decode_junction_foes(r: &mut Reader<'_>) -> Result<Vec<JunctionFoe>, TraciError> {
    r.compound()?;
    let n = r.typed_count()?;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        out.push(JunctionFoe {
            foe_id: r.typed_string()?,
            ego_dist_m: r.typed_f64()?,
            foe_dist_m: r.typed_f64()?,
            ego_exit_dist_m: r.typed_f64()?,
            foe_exit_dist_m: r.typed_f64()?,
            ego_lane: r.typed_string()?,
            foe_lane: r.typed_string()?,
            ego_response: r.typed_u8()? != 0,
            foe_response: r.typed_u8()? != 0,
        });
    }
    Ok(out)
}

/// Decode a `TL_COMPLETE_DEFINITION_RYG` value.
pub fn decode_logics(r: &mut Reader<'_>) -> Result<Vec<Logic>, TraciError> {
    let n = r.compound()?;
    let mut out = Vec::new();
    for _ in 0..n {
        r.compound()?;
        let program_id = r.typed_string()?;
        let kind = r.typed_i32()?;
        let current = r.typed_i32()?;
        let n_ph = r.compound()?;
        let mut phases = Vec::with_capacity(n_ph);
        for _ in 0..n_ph {
            r.compound()?;
            let duration_s = r.typed_f64()?;
            let state = r.typed_string()?;
            let min_dur_s = r.typed_f64()?;
            let max_dur_s = r.typed_f64()?;
            let n_next = r.compound()?;
            let mut next = Vec::new();
            for _ in 0..n_next {
                let k = r.typed_i32()?;
                if let Ok(k) = usize::try_from(k) {
                    next.push(k);
                }
            }
            let _name = r.typed_string()?;
            phases.push(Phase {
                duration_s,
                state,
                min_dur_s,
                max_dur_s,
                next,
            });
        }
        let n_par = r.compound()?;
        for _ in 0..n_par {
            r.typed_string_list()?;
        }
        out.push(Logic {
            program_id,
            kind,
            current_phase: usize::try_from(current).unwrap_or(0),
            phases,
        });
    }
    Ok(out)
}
