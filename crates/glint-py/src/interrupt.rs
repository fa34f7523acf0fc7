//! Long work with the interpreter lock released, and Ctrl-C honoured. Python runs signal
//! handlers only on its main thread while it holds the lock, so the work runs on a thread of
//! its own while the calling thread waits, taking the lock every 50 ms to run pending
//! handlers (`PyErr_CheckSignals`). A handler that raises (SIGINT: `KeyboardInterrupt`) sets
//! the stop flag, which a render polls before each tile, and the exception is raised once
//! the work has stopped. On other threads (a Dask worker's) there are no handlers to run.

use glint_core::render::RenderObserver;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{RecvTimeoutError, channel};
use std::time::Duration;

/// How often the waiting thread looks for a pending signal.
const POLL: Duration = Duration::from_millis(50);

/// Asks a render to stop before its next tile.
#[derive(Debug, Default)]
pub struct StopFlag(AtomicBool);

impl RenderObserver for StopFlag {
    fn should_stop(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// Runs `work` without the interpreter lock; a signal handler's exception stops it and is
/// raised instead of its result.
pub fn run_interruptibly<T: Send>(py: Python<'_>, work: impl FnOnce(&StopFlag) -> T + Send) -> PyResult<T> {
    let stop = StopFlag::default();
    let mut raised: Option<PyErr> = None;
    let finished = py.detach(|| {
        let (sender, receiver) = channel();
        std::thread::scope(|scope| {
            let stop = &stop;
            scope.spawn(move || {
                // The receiver outlives the scope's threads, so the send cannot fail.
                let _ = sender.send(work(stop));
            });
            loop {
                match receiver.recv_timeout(POLL) {
                    Ok(result) => return Some(result),
                    Err(RecvTimeoutError::Timeout) => {
                        if raised.is_none()
                            && let Err(error) = Python::attach(|py| py.check_signals())
                        {
                            raised = Some(error);
                            stop.0.store(true, Ordering::Relaxed);
                        }
                    }
                    // The work panicked; the scope raises the panic when it ends.
                    Err(RecvTimeoutError::Disconnected) => return None,
                }
            }
        })
    });
    if let Some(error) = raised {
        return Err(error);
    }
    finished.ok_or_else(|| PyRuntimeError::new_err("the render stopped without a result"))
}
