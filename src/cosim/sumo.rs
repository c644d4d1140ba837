//! Finding, starting and stopping SUMO.
//!
//! ecodrive starts `sumo` itself, on a free loopback port, with the run's
//! seed, a 0.1 s step and SUMO's collision checks on (junctions included,
//! action `warn`, so a collision is counted and the run goes on; a
//! collision is a real overlap: `--collision.mingap-factor 0`). The
//! process is stopped when the [`Sumo`] value is dropped: the TraCI
//! connection is closed (SUMO exits by itself), and a process still
//! running after that is killed and reaped, also after an error.

use super::traci::{Connection, TraciError};
use super::CosimError;
use std::io::Read;
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The SUMO version ecodrive is tested with.
pub const SUMO_VERSION: &str = "1.28.0";

/// What to install when SUMO is missing.
pub const INSTALL_HINT: &str = "install SUMO 1.28.0 from PyPI: `python3 -m venv .venv && \
.venv/bin/pip install eclipse-sumo==1.28.0`, then pass `--sumo-binary \
$(.venv/bin/python -c 'import sumo; print(sumo.SUMO_HOME)')/bin/sumo` or export \
SUMO_HOME=$(.venv/bin/python -c 'import sumo; print(sumo.SUMO_HOME)')";

/// Locate the `sumo` binary: `explicit` (e.g. `--sumo-binary`), then
/// `$SUMO_HOME/bin/sumo`, then `sumo` on `PATH`.
pub fn find_sumo(explicit: Option<&Path>) -> Result<PathBuf, CosimError> {
    let mut tried = Vec::new();
    if let Some(p) = explicit {
        if p.is_file() {
            return Ok(p.to_path_buf());
        }
        return Err(CosimError::SumoNotFound {
            tried: format!("--sumo-binary {} (no such file)", p.display()),
            hint: INSTALL_HINT.into(),
        });
    }
    if let Some(home) = std::env::var_os("SUMO_HOME") {
        let p = Path::new(&home).join("bin").join(exe("sumo"));
        if p.is_file() {
            return Ok(p);
        }
        tried.push(format!(
            "SUMO_HOME/bin/sumo = {} (no such file)",
            p.display()
        ));
    } else {
        tried.push("SUMO_HOME (not set)".into());
    }
    if let Some(path) = std::env::var_os("PATH") {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(exe("sumo"));
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    tried.push("`sumo` on PATH (not found)".into());
    Err(CosimError::SumoNotFound {
        tried: tried.join("; "),
        hint: INSTALL_HINT.into(),
    })
}

fn exe(name: &str) -> String {
    format!("{name}{}", std::env::consts::EXE_SUFFIX)
}

/// The SUMO inputs of a run.
#[derive(Debug, Clone)]
pub enum SumoInputs {
    /// A `.sumocfg` file.
    Config(PathBuf),
    /// A network, route files and optional additional files.
    Files {
        /// `--net-file`.
        net: PathBuf,
        /// `--route-files`.
        routes: Vec<PathBuf>,
        /// `--additional-files`.
        additional: Vec<PathBuf>,
    },
}

/// The folder a configuration's relative paths are relative to.
fn config_dir(cfg: &Path) -> &Path {
    cfg.parent().unwrap_or_else(|| Path::new("."))
}

/// The `value` of the first element named `tag` in a `.sumocfg`, or None
/// when the configuration has no such element.
fn config_value(cfg: &Path, tag: &str) -> Result<Option<String>, CosimError> {
    let file = cfg.display().to_string();
    let bad = |message: String| CosimError::Input {
        file: file.clone(),
        message,
    };
    let text = std::fs::read_to_string(cfg)
        .map_err(|e| bad(format!("cannot read the SUMO configuration: {e}")))?;
    let mut reader = quick_xml::Reader::from_str(&text);
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e))
                if e.name().as_ref() == tag.as_bytes() =>
            {
                return e
                    .attributes()
                    .flatten()
                    .find(|a| a.key.as_ref() == b"value")
                    .map(|a| String::from_utf8_lossy(&a.value).into_owned())
                    .filter(|v| !v.trim().is_empty())
                    .map(Some)
                    .ok_or_else(|| bad(format!("<{tag}>: expected a `value` attribute")));
            }
            Ok(quick_xml::events::Event::Eof) => return Ok(None),
            Ok(_) => {}
            Err(e) => return Err(bad(format!("XML syntax: {e}"))),
        }
    }
}

impl SumoInputs {
    /// The network file SUMO reads: `--net`, or the `<net-file value=…>`
    /// of the `.sumocfg` (relative to the configuration's folder).
    pub fn net_file(&self) -> Result<PathBuf, CosimError> {
        match self {
            Self::Files { net, .. } => Ok(net.clone()),
            Self::Config(cfg) => {
                // a missing configuration: the same message as at SUMO's start
                self.check()?;
                match config_value(cfg, "net-file")? {
                    Some(value) => Ok(config_dir(cfg).join(value.trim())),
                    None => Err(CosimError::Input {
                        file: cfg.display().to_string(),
                        message: "no <net-file value=\"…\"/> in the configuration: the co-simulation reads the network for the speed limits and grades ahead".into(),
                    }),
                }
            }
        }
    }

    /// The additional files SUMO reads: `--additional`, or the
    /// `<additional-files value=…>` of the `.sumocfg` (a list separated by
    /// commas or spaces, relative to the configuration's folder; none when
    /// the configuration has no such element).
    pub fn additional_files(&self) -> Result<Vec<PathBuf>, CosimError> {
        match self {
            Self::Files { additional, .. } => Ok(additional.clone()),
            Self::Config(cfg) => {
                let dir = config_dir(cfg);
                Ok(config_value(cfg, "additional-files")?
                    .map(|v| {
                        v.split(|c: char| c == ',' || c.is_whitespace())
                            .filter(|f| !f.is_empty())
                            .map(|f| dir.join(f))
                            .collect()
                    })
                    .unwrap_or_default())
            }
        }
    }

    fn check(&self) -> Result<(), CosimError> {
        let exists = |p: &Path, what: &str| {
            if p.is_file() {
                Ok(())
            } else {
                Err(CosimError::Input {
                    file: p.display().to_string(),
                    message: format!("{what}: no such file"),
                })
            }
        };
        match self {
            Self::Config(c) => exists(c, "SUMO configuration (--sumo-cfg)"),
            Self::Files {
                net,
                routes,
                additional,
            } => {
                exists(net, "network (--net)")?;
                if routes.is_empty() {
                    return Err(CosimError::Input {
                        file: net.display().to_string(),
                        message: "no route file given (--routes FILE[,FILE…])".into(),
                    });
                }
                for r in routes {
                    exists(r, "route file (--routes)")?;
                }
                for a in additional {
                    exists(a, "additional file (--additional)")?;
                }
                Ok(())
            }
        }
    }

    /// SUMO's input options, with `extra` additional files after the
    /// inputs' own (a configuration's list is repeated on the command line,
    /// which would otherwise replace it).
    fn args(&self, extra: &[PathBuf]) -> Result<Vec<String>, CosimError> {
        let join = |v: &[PathBuf]| {
            v.iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(",")
        };
        let mut a = match self {
            Self::Config(c) => vec!["-c".into(), c.display().to_string()],
            Self::Files { net, routes, .. } => vec![
                "--net-file".into(),
                net.display().to_string(),
                "--route-files".into(),
                join(routes),
            ],
        };
        let mut additional = match self {
            Self::Config(_) if extra.is_empty() => Vec::new(),
            _ => self.additional_files()?,
        };
        additional.extend_from_slice(extra);
        if !additional.is_empty() {
            a.push("--additional-files".into());
            a.push(join(&additional));
        }
        Ok(a)
    }
}

/// Options of a SUMO process.
#[derive(Debug, Clone)]
pub struct LaunchOptions {
    /// The `sumo` binary.
    pub binary: PathBuf,
    /// Inputs.
    pub inputs: SumoInputs,
    /// `--seed`.
    pub seed: u64,
    /// `--step-length`, s.
    pub step_s: f64,
    /// Save random number generator states with the simulation state
    /// (`--save-state.rng`; the oracle predictor's look-ahead restores them).
    pub save_rng: bool,
    /// Where SUMO's log goes.
    pub log_file: PathBuf,
    /// Additional files read after the inputs' own (the controlled cars'
    /// vehicle type, [`crate::cosim::yielding::controlled_vtype_xml`]).
    pub extra_additional: Vec<PathBuf>,
    /// Further command-line options (the replay recording's outputs,
    /// [`crate::cosim::replay::ReplayRecording::sumo_args`]).
    pub extra_args: Vec<String>,
}

/// A running SUMO with its TraCI connection.
#[derive(Debug)]
pub struct Sumo {
    child: Option<Child>,
    /// The TraCI connection.
    pub conn: Connection,
    /// SUMO's version string (`SUMO v1_28_0+…` or `SUMO 1.28.0`).
    pub version: String,
    /// TraCI API version.
    pub api: i32,
    log_file: PathBuf,
}

/// Held from choosing a port until SUMO accepted the connection on it, so
/// that two runs of this process started at once (the baseline beside the
/// co-simulation, [`crate::cosim::pair`]) can neither pick the same port nor
/// connect to each other's SUMO.
static STARTING: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn free_port() -> Result<u16, std::io::Error> {
    let l = TcpListener::bind(("127.0.0.1", 0))?;
    Ok(l.local_addr()?.port())
}

fn log_tail(path: &Path) -> String {
    let mut s = String::new();
    if let Ok(mut f) = std::fs::File::open(path) {
        let _ = f.read_to_string(&mut s);
    }
    let lines: Vec<&str> = s.lines().collect();
    let tail = &lines[lines.len().saturating_sub(12)..];
    if tail.is_empty() {
        "(no output)".into()
    } else {
        tail.join("\n")
    }
}

impl Sumo {
    /// Start SUMO and connect to it.
    pub fn start(opts: &LaunchOptions) -> Result<Self, CosimError> {
        opts.inputs.check()?;
        // a panic elsewhere while holding it leaves nothing to repair
        let _starting = STARTING.lock().unwrap_or_else(|p| p.into_inner());
        let mut last_err = String::new();
        // The port is free when chosen; another process may take it before
        // SUMO binds it, so a failed start is retried on a new port.
        for _attempt in 0..3 {
            let port = free_port().map_err(|e| CosimError::SumoStart {
                binary: opts.binary.display().to_string(),
                message: format!("no free loopback port: {e}"),
            })?;
            let log = std::fs::File::create(&opts.log_file).map_err(|e| CosimError::Input {
                file: opts.log_file.display().to_string(),
                message: format!("cannot create SUMO's log file: {e}"),
            })?;
            let log2 = log.try_clone().map_err(|e| CosimError::SumoStart {
                binary: opts.binary.display().to_string(),
                message: e.to_string(),
            })?;
            let mut cmd = Command::new(&opts.binary);
            cmd.args(opts.inputs.args(&opts.extra_additional)?)
                .arg("--remote-port")
                .arg(port.to_string())
                .arg("--seed")
                .arg(opts.seed.to_string())
                .arg("--step-length")
                .arg(format!("{}", opts.step_s))
                .args([
                    "--collision.check-junctions",
                    "--collision.action",
                    "warn",
                    "--collision.mingap-factor",
                    "0",
                    "--no-step-log",
                    "--duration-log.disable",
                ])
                .args(&opts.extra_args)
                .stdin(Stdio::null())
                .stdout(Stdio::from(log))
                .stderr(Stdio::from(log2));
            if opts.save_rng {
                cmd.arg("--save-state.rng");
            }
            // a loaded state continues the run: keep its values exact
            // enough not to move anything (SUMO's default is 2 decimals)
            cmd.args(["--save-state.precision", "9"]);
            let mut child = cmd.spawn().map_err(|e| CosimError::SumoStart {
                binary: opts.binary.display().to_string(),
                message: format!("{e}; {INSTALL_HINT}"),
            })?;
            let start = Instant::now();
            let conn = loop {
                if let Ok(Some(status)) = child.try_wait() {
                    last_err = format!(
                        "SUMO exited ({status}) before accepting the connection:\n{}",
                        log_tail(&opts.log_file)
                    );
                    break None;
                }
                match Connection::connect(port, Duration::from_millis(200)) {
                    Ok(c) => break Some(c),
                    Err(e) if start.elapsed() > Duration::from_secs(60) => {
                        last_err = format!("no TraCI connection on port {port} after 60 s: {e}");
                        let _ = child.kill();
                        let _ = child.wait();
                        break None;
                    }
                    Err(_) => {}
                }
            };
            let Some(conn) = conn else {
                let _ = child.wait();
                if last_err.contains("exited") && !last_err.contains("ddress") {
                    // a configuration error, not a port race: do not retry
                    break;
                }
                continue;
            };
            conn.set_timeout(Some(Duration::from_secs(300)))
                .map_err(|e| traci_err(0.0, e))?;
            let mut sumo = Sumo {
                child: Some(child),
                conn,
                version: String::new(),
                api: 0,
                log_file: opts.log_file.clone(),
            };
            let (api, version) = match sumo.conn.version() {
                Ok(v) => v,
                Err(e) => {
                    // SUMO may accept the connection and then fail on its inputs
                    if let Some(child) = sumo.child.as_mut() {
                        let t0 = Instant::now();
                        while t0.elapsed() < Duration::from_secs(5) {
                            if let Ok(Some(_)) = child.try_wait() {
                                break;
                            }
                            std::thread::sleep(Duration::from_millis(10));
                        }
                    }
                    return Err(CosimError::SumoStart {
                        binary: opts.binary.display().to_string(),
                        message: format!(
                            "SUMO exited or failed during the TraCI handshake ({e}):\n{}",
                            log_tail(&opts.log_file)
                        ),
                    });
                }
            };
            sumo.api = api;
            sumo.version = version;
            return Ok(sumo);
        }
        Err(CosimError::SumoStart {
            binary: opts.binary.display().to_string(),
            message: last_err,
        })
    }

    /// SUMO's log so far (its last lines).
    pub fn log_tail(&self) -> String {
        log_tail(&self.log_file)
    }

    /// Close the connection and wait for SUMO to exit (killed after 10 s).
    pub fn shutdown(&mut self) -> Result<(), CosimError> {
        let closed = self.conn.close();
        let Some(mut child) = self.child.take() else {
            return Ok(());
        };
        let t0 = Instant::now();
        loop {
            match child.try_wait() {
                Ok(Some(_)) => break,
                Ok(None) if t0.elapsed() < Duration::from_secs(10) => {
                    std::thread::sleep(Duration::from_millis(10))
                }
                _ => {
                    let _ = child.kill();
                    let _ = child.wait();
                    break;
                }
            }
        }
        closed.map_err(|e| traci_err(f64::NAN, e))
    }
}

impl Drop for Sumo {
    fn drop(&mut self) {
        if let Some(mut child) = self.child.take() {
            // An error path: SUMO may be mid-step; do not wait for it.
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

/// A TraCI error at simulation time `t_s`.
pub fn traci_err(t_s: f64, e: TraciError) -> CosimError {
    CosimError::Traci { t_s, source: e }
}
