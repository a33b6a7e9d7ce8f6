//! Progress of long commands (train, eval, synth, predict) on stderr: an indicatif bar on a
//! terminal, plain lines elsewhere (CI logs, `> file`), at most one every `PLAIN_EVERY` and one at
//! the end, so a redirected log stays readable. `GEOSTEREO_PROGRESS=plain|bar|off` overrides the
//! terminal check.
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// The interval of plain progress lines.
pub const PLAIN_EVERY: Duration = Duration::from_secs(30);

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Bar,
    Plain,
    Off,
}

fn mode() -> Mode {
    match std::env::var("GEOSTEREO_PROGRESS").as_deref() {
        Ok("bar") => Mode::Bar,
        Ok("plain") => Mode::Plain,
        Ok("off") => Mode::Off,
        _ if std::io::stderr().is_terminal() => Mode::Bar,
        _ => Mode::Plain,
    }
}

pub struct Progress {
    what: String,
    total: u64,
    mode: Mode,
    bar: Option<ProgressBar>,
    last: Option<Instant>,
}

impl Progress {
    /// Progress of `what` over `total` items, `start` of them already done (a resumed run).
    pub fn new(what: &str, total: u64, start: u64) -> Progress {
        let mode = mode();
        let bar = (mode == Mode::Bar).then(|| {
            let b = ProgressBar::new(total).with_position(start);
            b.set_style(
                ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg} ({per_sec}, ETA {eta})")
                    .expect("a valid template")
                    .progress_chars("=> "),
            );
            b.set_prefix(what.to_string());
            b.reset_eta();
            b
        });
        Progress { what: what.to_string(), total, mode, bar, last: None }
    }

    /// `done` items finished; `msg` is the current state (a loss, a scene name).
    pub fn set(&mut self, done: u64, msg: &str) {
        if let Some(b) = &self.bar {
            b.set_position(done);
            b.set_message(msg.to_string());
            return;
        }
        let due = self.last.is_none_or(|t| t.elapsed() >= PLAIN_EVERY) || done == self.total;
        if self.mode == Mode::Plain && due {
            eprintln!("{} {done}/{} {msg}", self.what, self.total);
            self.last = Some(Instant::now());
        }
    }

    /// A line above the bar (or a plain line).
    pub fn println(&self, line: &str) {
        match &self.bar {
            Some(b) => b.println(line),
            None if self.mode != Mode::Off => eprintln!("{line}"),
            None => {}
        }
    }

    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

/// A spinner for one stage of unknown length (predict's stages) on a terminal; nothing elsewhere.
pub fn spinner(what: &str) -> Option<ProgressBar> {
    (mode() == Mode::Bar).then(|| {
        let s = ProgressBar::new_spinner();
        s.set_message(what.to_string());
        s.enable_steady_tick(Duration::from_millis(120));
        s
    })
}
