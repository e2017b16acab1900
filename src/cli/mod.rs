//! The `linesail` command line.

/// `print!` to stdout that ends the command with exit status 1 and a message when the write
/// fails (a full disk, a closed file), instead of panicking as `print!` does. A closed
/// pipe still ends the program quietly (SIGPIPE, in [`main`]). Only in functions that
/// return `Result<_, Failure>`.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout(), $($arg)*).map_err($crate::cli::stdout_failed)?
    }};
}

/// [`out!`] with a newline, as `println!`.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout(), $($arg)*).map_err($crate::cli::stdout_failed)?
    }};
}

mod chart;
mod document;
mod load;
mod long;
mod map;
mod montecarlo;
#[cfg(feature = "gui")]
mod render;
mod report;
mod shard;
mod size;
mod study;
mod sweep;
mod table;

use anyhow::Result;
use clap::{Args, Parser, Subcommand};
use linesail::case;
use std::path::PathBuf;
use std::process::ExitCode;

/// Lines-first parachute deployment and line-sail simulation (ft, lb, slug, s).
///
/// With no command, opens the desktop app on the F-111 case (or the last case used).
#[derive(Parser, Debug)]
#[command(name = "linesail", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// The desktop app: open this case (a built-in name or a RON file) instead of the last
    /// one used.
    #[arg(long, value_name = "CASE")]
    pub case: Option<String>,
    /// The desktop app: open this measured-data CSV file over the model.
    #[arg(long, value_name = "FILE.csv")]
    pub data: Option<PathBuf>,
}

/// A case and its overrides, shared by every command that runs one.
#[derive(Args, Debug, Clone)]
pub struct CaseArgs {
    /// A built-in case name (see `linesail cases`) or a path to a RON case file.
    pub case: String,
    /// Override a field: PATH=VALUE, for example flight.aoa_deg=12 or
    /// solver.integrator=euler. Repeatable; an unknown PATH lists the valid ones.
    #[arg(long = "set", value_name = "PATH=VALUE", value_parser = load::parse_set)]
    pub set: Vec<(String, String)>,
    /// Run even when a run is estimated past the work limit of a minute (sets
    /// solver.allow_long; docs/guide/limits.md). `run` and `render` show a long run's
    /// progress on a terminal and stop cleanly on Ctrl-C.
    #[arg(long)]
    pub long: bool,
}

impl CaseArgs {
    /// The overrides: every `--set`, then `--long`'s.
    pub fn overrides(&self) -> Vec<(String, String)> {
        let mut out = self.set.clone();
        if self.long {
            out.push(("solver.allow_long".into(), "true".into()));
        }
        out
    }
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the built-in cases.
    Cases,
    /// Print the resolved case, every default filled in (JSON, or RON with --ron).
    Case {
        #[command(flatten)]
        case: CaseArgs,
        /// Print RON instead of JSON.
        #[arg(long)]
        ron: bool,
    },
    /// Run a case and print its summary.
    Run {
        #[command(flatten)]
        case: CaseArgs,
        /// Print the summary as one JSON object.
        #[arg(long)]
        json: bool,
        /// Also list every event (readable output only).
        #[arg(long)]
        events: bool,
        /// Write the sampled time history to this CSV file.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Compare the run with this measured-data CSV file (film points, histories, event
        /// times): the rms distances and each measured figure beside the model's.
        #[arg(long, value_name = "FILE.csv")]
        data: Option<PathBuf>,
        /// Also run the resolution check, as the app does: the case at twice the nodes (the
        /// step following the segments) and at half the step (the nodes as given), with
        /// each figure's change under each; a change past 5 % is flagged.
        #[arg(long)]
        check: bool,
    },
    /// Rerun a case at 1x, 2x, 4x, ... its node counts (the time step following the
    /// segments), its step alone refined (`--refine time`) or its nodes alone
    /// (`--refine space`), and show how each figure moves: the change between the two
    /// finest levels, the observed order of convergence and Richardson's estimate of the
    /// limit.
    Converge(study::ConvergeArgs),
    /// Find the values of one input that put a figure in a target band (a grid refined
    /// around every crossing and band edge; the response may jump).
    Fit(study::FitArgs),
    /// Render the deployment view to PNG: one instant, several overlaid, or the whole run
    /// as a numbered frame sequence.
    #[cfg(feature = "gui")]
    Render(render::RenderArgs),
    /// Render the deployment view to PNG: not in this build, which has no renderer (built
    /// with --no-default-features).
    #[cfg(not(feature = "gui"))]
    Render(chart::NoRenderer),
    /// Run a case once per value of one field and tabulate the summary figures.
    Sweep(sweep::SweepArgs),
    /// Map a figure over a grid of two inputs (every cell a full run, on all cores), with
    /// the line-sail boundary; when one input is pilot.cds_scale, the smallest pilot factor
    /// without sail per value of the other.
    Map(map::MapArgs),
    /// Run a case over random draws of its uncertain inputs: the spread of line stretch,
    /// canopy stretch and loads, and the probability of line sail with its interval.
    #[command(name = "montecarlo")]
    MonteCarlo(montecarlo::MonteCarloArgs),
    /// Size a design input: the smallest (or largest) value that meets every requirement
    /// (no line sail, a snatch under a rating, line stretch before a time) at every point
    /// of a flight envelope, by bisection at each point, optionally under dispersions;
    /// which point and requirement govern, and the runs it took against the map's.
    Size(size::SizeArgs),
    /// Write a report an engineer can hand on: one self-contained HTML file with the case
    /// in full, the deployment's pictures, its time histories, the events and loads, the
    /// resolution check and the rounding probe, and its provenance. Given the JSON of
    /// `converge`, `map`, `montecarlo` or `size` (a .json file), the study's tables and charts.
    Report(document::ReportArgs),
    /// Reassemble the part files of a sharded sweep, map, Monte Carlo study or sizing into exactly
    /// the output of the unsharded study.
    Merge(shard::MergeArgs),
    /// Print a link that opens the case in the web app (the case, compressed, in the URL's
    /// fragment).
    Link {
        #[command(flatten)]
        case: CaseArgs,
        /// The web app's address.
        #[arg(long, default_value = "http://127.0.0.1:8080/", value_name = "URL")]
        url: String,
        /// A second case (built-in name or .ron file) the link opens Compare with.
        #[arg(long, value_name = "CASE")]
        compare: Option<String>,
    },
}

/// A failure, and the exit status it maps to.
pub enum Failure {
    /// Bad input or usage: exit 2.
    Input(anyhow::Error),
    /// The run itself failed: exit 1.
    Run(anyhow::Error),
    /// Ctrl-C stopped a run before it wrote anything: exit 130, as a shell reports SIGINT.
    Interrupted(String),
}

impl Failure {
    fn input(e: impl Into<anyhow::Error>) -> Self {
        Failure::Input(e.into())
    }
}

/// A failed write to stdout: the run's failure (exit 1), naming what failed.
pub(crate) fn stdout_failed(e: std::io::Error) -> Failure {
    Failure::Run(anyhow::anyhow!("writing to standard output: {e}"))
}

/// Maps a library error to its exit class.
pub fn classify(e: linesail::Error) -> Failure {
    match e {
        linesail::Error::Case(c) => Failure::Input(c.into()),
        linesail::Error::Sim(s) => Failure::Run(s.into()),
    }
}

/// Runs the command line; returns the process exit status.
pub fn main() -> ExitCode {
    // Output piped into `head` and closed early ends the program quietly, as it does any
    // Unix tool, instead of a panic from println! on the broken pipe.
    #[cfg(unix)]
    // SAFETY: restoring the default action of one signal, before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    quiet_device_select();
    let cli = Cli::parse();
    let result = match cli.command {
        None => open_app(cli.case.as_deref(), cli.data.as_deref()),
        Some(_) if cli.case.is_some() || cli.data.is_some() => {
            Err(Failure::input(anyhow::anyhow!(
                "--case and --data before a command are the desktop app's; give a command's own options after it (linesail run CASE --data FILE)"
            )))
        }
        Some(cmd) => dispatch(cmd),
    };
    // What is still buffered (a table's last line without its newline) is written now, so
    // that its failure is reported too rather than lost at exit.
    let result = result.and_then(|()| {
        use std::io::Write as _;
        std::io::stdout().flush().map_err(stdout_failed)
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
        Err(Failure::Run(e)) => {
            eprintln!("run failed: {e:#}");
            ExitCode::from(1)
        }
        Err(Failure::Interrupted(why)) => {
            eprintln!("{why}");
            ExitCode::from(130)
        }
    }
}

/// Mesa's Vulkan device-select layer asks Wayland which display to prefer, and where no
/// session is (no XDG_RUNTIME_DIR: a batch job, CI, a container) libwayland prints "error:
/// XDG_RUNTIME_DIR is invalid or not set" for every adapter search, though nothing is
/// wrong. Without a session there is no display to prefer, so the layer is switched off
/// (its own NODEVICE_SELECT) unless the user chose a device (MESA_VK_DEVICE_SELECT) or set
/// it either way. Before any thread starts: the environment is changed once, here.
fn quiet_device_select() {
    let session =
        std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
    let chosen = std::env::var_os("NODEVICE_SELECT").is_some()
        || std::env::var_os("MESA_VK_DEVICE_SELECT").is_some();
    if !session && !chosen {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
}

fn dispatch(cmd: Command) -> Result<(), Failure> {
    match cmd {
        Command::Cases => {
            let w = case::BUILTIN
                .iter()
                .map(|b| b.name.len())
                .max()
                .unwrap_or(0);
            for b in case::BUILTIN {
                outln!("{:<w$}  {}", b.name, b.title);
            }
            Ok(())
        }
        Command::Case { case, ron } => {
            let c = load::load_case(&case.case, &case.overrides()).map_err(Failure::input)?;
            if ron {
                out!("{}", case::to_ron(&c));
            } else {
                outln!("{}", case::to_json(&c));
            }
            Ok(())
        }
        Command::Run {
            case,
            json,
            events,
            csv,
            data,
            check,
        } => run(&case, json, events, csv, data.as_deref(), check),
        Command::Converge(args) => study::converge(&args),
        Command::Fit(args) => study::fit(&args),
        Command::Sweep(args) => sweep::sweep(&args),
        Command::Map(args) => map::map(&args),
        Command::MonteCarlo(args) => montecarlo::montecarlo(&args),
        Command::Size(args) => size::size(&args),
        Command::Merge(args) => merge(&args),
        Command::Report(args) => document::report(&args),
        Command::Link { case, url, compare } => {
            let c = load::load_case(&case.case, &case.overrides()).map_err(Failure::input)?;
            let other = compare
                .as_deref()
                .map(|name| load::load_case(name, &[]))
                .transpose()
                .map_err(Failure::input)?;
            let base = url.split('#').next().unwrap_or(&url);
            outln!("{base}#{}", case::link::fragment(&c, other.as_ref()));
            Ok(())
        }
        #[cfg(feature = "gui")]
        Command::Render(args) => render::render(&args),
        #[cfg(not(feature = "gui"))]
        Command::Render(_) => Err(chart::no_renderer("`linesail render`")),
    }
}

fn merge(a: &shard::MergeArgs) -> Result<(), Failure> {
    let (fp, items, kind) = shard::read_and_merge(a)?;
    let n = items.len();
    match fp.study.as_str() {
        "map" => map::merged(&fp, items, kind, &a.out)?,
        "montecarlo" => montecarlo::merged(&fp, items, kind, &a.out)?,
        "sweep" => sweep::merged(&fp, items, kind, &a.out)?,
        "size" => size::merged(&fp, items, kind, &a.out)?,
        other => {
            return Err(Failure::input(anyhow::anyhow!(
                "the parts are of a `{other}` study, which this linesail cannot merge"
            )))
        }
    }
    eprintln!(
        "merged {} parts, {n} items of a {} study, into {}",
        a.parts.len(),
        fp.study,
        a.out.display()
    );
    Ok(())
}

/// Opens the desktop app, on a case and data file from the command line if given (both
/// read before the window opens, so that a bad file is an error here, not a status line).
fn open_app(case: Option<&str>, data: Option<&std::path::Path>) -> Result<(), Failure> {
    // Without the renderer the app is refused before any file is read.
    #[cfg(not(feature = "gui"))]
    {
        let _ = (case, data);
        Err(chart::no_renderer("the desktop app"))
    }
    #[cfg(feature = "gui")]
    {
        let case = case
            .map(|c| load::load_case(c, &[]).map(|k| (k, c.to_string())))
            .transpose()
            .map_err(Failure::input)?;
        let data = load::data_arg(data)?;
        linesail::app::run_native(linesail::app::Startup { case, data })
            .map_err(|e| Failure::Run(anyhow::anyhow!("the window could not open: {e}")))
    }
}

fn run(
    args: &CaseArgs,
    json: bool,
    events: bool,
    csv: Option<PathBuf>,
    data: Option<&std::path::Path>,
    check: bool,
) -> Result<(), Failure> {
    let loaded = load::Loaded::new(&args.case, &args.overrides()).map_err(Failure::input)?;
    let c = loaded.case.clone();
    // The checks' cases are made before anything runs, so that a case they cannot refine
    // fails at once.
    let checks = check
        .then(|| {
            let nodes = linesail::study::resolution::nodes_case(&c)?;
            let step = linesail::study::resolution::step_case(&c)?;
            Ok::<_, linesail::CaseError>((nodes, step))
        })
        .transpose()
        .map_err(Failure::input)?;
    let data = load::data_arg(data)?;
    // Check the CSV's folder before spending the run.
    if let Some(path) = &csv {
        check_writable(path).map_err(Failure::Input)?;
    }
    let (out, checked) = match &checks {
        None => (long::run(&c, "run")?, None),
        Some((nodes, step)) => {
            let (run, (n, s)) = rayon::join(
                || long::run(&c, "run"),
                || rayon::join(|| long::run(nodes, "2x nodes"), || long::run(step, "dt/2")),
            );
            let (run, n, s) = (run?, n?, s?);
            let rows = linesail::study::resolution::rows(&run.summary, &n.summary, &s.summary);
            (run, Some(rows))
        }
    };
    if let Some(path) = &csv {
        linesail::files::write_atomic_with(path, |w| linesail::export::write_csv(w, &out))
            .map_err(Failure::Input)?;
    }
    let comparison = data
        .as_ref()
        .map(|d| linesail::measured::compare(d, &out.timeline, &out.case));
    if json {
        let r = report::RunReport {
            case: &c.name,
            overrides: loaded.overrides(),
            summary: &out.summary,
            measured: comparison.as_ref(),
            resolution: checked.as_deref(),
        };
        outln!(
            "{}",
            serde_json::to_string_pretty(&r).expect("a summary always serializes")
        );
    } else {
        out!(
            "{}",
            report::summary_table(&loaded.title(&[]), &c, &out.summary)
        );
        if events {
            out!("{}", report::events_table(&out.summary));
        }
        if let Some(cmp) = &comparison {
            out!("{}", report::comparison_table(cmp));
        }
        if let Some(rows) = &checked {
            out!("{}", report::resolution_table(rows));
        }
    }
    Ok(())
}

/// Fails unless `path` can be created: its folder exists and it is not a folder itself.
pub fn check_writable(path: &std::path::Path) -> Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    if !dir.is_dir() {
        anyhow::bail!(
            "cannot write {}: no folder {}",
            path.display(),
            dir.display()
        );
    }
    if path.is_dir() {
        anyhow::bail!("cannot write {}: it is a folder", path.display());
    }
    Ok(())
}
