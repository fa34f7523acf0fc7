//! SIGINT and SIGTERM during a render: the first asks the render to stop (it finishes the
//! tiles in flight and writes what it has), a second exits at once with the same status.
//!
//! The handlers only store into atomics, the one thing a signal handler may safely do
//! (signal-hook's `flag` module); the render polls them between tiles.

use signal_hook::consts::signal::{SIGINT, SIGTERM};
use signal_hook::flag;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// The signals that stop a render.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopSignal {
    /// SIGINT, Ctrl-C at a terminal.
    Interrupt,
    /// SIGTERM, what `kill` and service managers send.
    Terminate,
}

impl StopSignal {
    const ALL: [StopSignal; 2] = [StopSignal::Interrupt, StopSignal::Terminate];

    fn number(self) -> i32 {
        match self {
            StopSignal::Interrupt => SIGINT,
            StopSignal::Terminate => SIGTERM,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            StopSignal::Interrupt => "SIGINT",
            StopSignal::Terminate => "SIGTERM",
        }
    }

    /// 128 + the signal's number, the status a shell reports for a process the signal ended
    /// (130 for SIGINT, 143 for SIGTERM).
    pub fn exit_status(self) -> u8 {
        match self {
            StopSignal::Interrupt => 130,
            StopSignal::Terminate => 143,
        }
    }
}

/// Whether a stop signal has arrived, shared with the signal handlers.
#[derive(Debug)]
pub struct StopRequest {
    /// The number of the last stop signal received, 0 for none.
    received: Arc<AtomicUsize>,
}

impl StopRequest {
    /// Installs the handlers for every [`StopSignal`].
    pub fn install() -> std::io::Result<Self> {
        let received = Arc::new(AtomicUsize::new(0));
        let armed = Arc::new(AtomicBool::new(false));
        for signal in StopSignal::ALL {
            let number = signal.number();
            // The exit goes first, so it sees `armed` as the previous signal left it: the first
            // signal arms it, the second exits (signal-hook's documented double Ctrl-C).
            flag::register_conditional_shutdown(number, i32::from(signal.exit_status()), Arc::clone(&armed))?;
            flag::register(number, Arc::clone(&armed))?;
            flag::register_usize(number, Arc::clone(&received), number as usize)?;
        }
        Ok(Self { received })
    }

    /// The stop signal that arrived last, if any has.
    pub fn received(&self) -> Option<StopSignal> {
        let number = self.received.load(Ordering::Relaxed);
        StopSignal::ALL.into_iter().find(|signal| signal.number() as usize == number)
    }
}
