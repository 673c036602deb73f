//! Running fuzz sequences in worker processes, so that a crash or a hang of the FMU is
//! detected, attributed to its sequence, and the run continues with the next sequence.
//!
//! The worker is the `fmu-fuzz` binary started with `--worker`; it prints `SEQ <i>`
//! before sequence `i` and its [`Report`] lines (see [`Report::to_lines`]) followed by
//! `DONE` at the end of its batch.

use crate::fuzz::Report;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

/// Settings of a supervised run.
#[derive(Clone, Debug)]
pub struct Supervision {
    /// Sequences per worker process.
    pub batch: u64,
    /// A sequence that takes longer than this is a hang: the worker is killed.
    pub sequence_timeout: Duration,
    /// Extra arguments for every worker (e.g. `--max-calls 40`).
    pub worker_args: Vec<String>,
}

/// Run sequences `first..first + count` of `seed` against the library `so`, with
/// `worker_exe` (the `fmu-fuzz` binary) as worker. Progress goes to `progress`.
pub fn run_supervised(
    worker_exe: &Path,
    so: &Path,
    seed: u64,
    first: u64,
    count: u64,
    sup: &Supervision,
    mut progress: impl FnMut(u64, &Report),
) -> Result<Report, String> {
    let mut total = Report::default();
    let end = first + count;
    let mut next = first;
    while next < end {
        let n = sup.batch.min(end - next);
        let mut child = Command::new(worker_exe)
            .arg("--worker")
            .args(["--so", &so.display().to_string()])
            .args(["--seed", &seed.to_string(), "--first", &next.to_string(), "--sequences", &n.to_string()])
            .args(&sup.worker_args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("cannot start worker {}: {e}", worker_exe.display()))?;
        let stdout = child.stdout.take().ok_or("worker has no stdout")?;
        let (tx, rx) = mpsc::channel::<String>();
        let reader = std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        let mut batch = Report::default();
        let mut current = next;
        let mut done = false;
        let mut failure: Option<String> = None;
        loop {
            match rx.recv_timeout(sup.sequence_timeout) {
                Ok(line) => {
                    if let Some(i) = line.strip_prefix("SEQ ") {
                        current = i.trim().parse().unwrap_or(current);
                    } else if line == "DONE" {
                        done = true;
                    } else {
                        batch.parse_line(&line);
                    }
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    let _ = child.kill();
                    failure = Some(format!(
                        "sequence {current}: no progress for {:.0} s: hang (worker killed)",
                        sup.sequence_timeout.as_secs_f64()
                    ));
                    break;
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        let status = child.wait().map_err(|e| format!("waiting for the worker: {e}"))?;
        let _ = reader.join();
        if failure.is_none() && (!done || !status.success()) {
            failure = Some(format!("sequence {current}: the worker process died ({status}): crash"));
        }
        match failure {
            None => {
                total.merge(batch);
                next += n;
            }
            Some(f) => {
                // keep the counts of the sequences before the failing one; rerun after it
                let mut partial = Report::default();
                partial.violations.push(f);
                partial.sequences = current - next;
                total.merge(partial);
                next = current + 1;
            }
        }
        progress(next - first, &total);
    }
    Ok(total)
}
