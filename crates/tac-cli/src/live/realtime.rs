//! What a real-time loop on Linux asks of the system before it starts, and says when it cannot
//! have: its memory locked (`mlockall`: no page fault in the loop), a real-time scheduling
//! class for its thread (`SCHED_FIFO`, so a busy machine's other work waits for it; the
//! threads it starts afterwards inherit it), and a CPU of its own (`sched_setaffinity`). Each
//! is asked for separately; a refusal (no privilege, a container's limits) is reported with the
//! system's reason, and the loop runs anyway: its report then says why it may have been late.
//! The waits themselves are [`super::Ticker`]'s: absolute deadlines (`clock_nanosleep` on
//! `CLOCK_MONOTONIC` with `TIMER_ABSTIME`) and a short spin at the end.

use serde::Serialize;

/// One request's outcome.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Granted {
    /// Whether the system granted it.
    pub ok: bool,
    /// What was granted, or why not.
    pub what: String,
}

impl Granted {
    /// What was granted (`Ok`), or why not (`Err`).
    fn of(r: Result<String, String>) -> Self {
        match r {
            Ok(what) => Self { ok: true, what },
            Err(what) => Self { ok: false, what },
        }
    }
}

/// What the loop was given.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RealTime {
    /// Memory locked.
    pub memory_locked: Granted,
    /// The scheduling class.
    pub scheduler: Granted,
    /// The CPU it is pinned to.
    pub cpu: Granted,
}

impl RealTime {
    /// Whether everything asked for was granted.
    pub fn granted(&self) -> bool {
        self.memory_locked.ok && self.scheduler.ok && self.cpu.ok
    }

    /// One line for the console.
    pub fn summary(&self) -> String {
        let part = |name: &str, g: &Granted| {
            if g.ok {
                g.what.clone()
            } else {
                format!("no {name} ({})", g.what)
            }
        };
        format!(
            "{}; {}; {}",
            part("memory lock", &self.memory_locked),
            part("real-time scheduling", &self.scheduler),
            part("CPU affinity", &self.cpu)
        )
    }
}

/// Asks for the memory lock, `SCHED_FIFO` at `priority` (1-99) and the CPU `cpu` (`None`: the
/// last one this process may run on).
#[cfg(target_os = "linux")]
pub fn enter(priority: u8, cpu: Option<usize>) -> RealTime {
    use nix::sched::{CpuSet, sched_getaffinity, sched_setaffinity};
    use nix::sys::mman::{MlockAllFlags, mlockall};
    use nix::unistd::Pid;
    use thread_priority::{
        RealtimeThreadSchedulePolicy, ThreadPriority, ThreadSchedulePolicy,
        set_thread_priority_and_policy, thread_native_id,
    };
    let memory_locked = mlockall(MlockAllFlags::MCL_CURRENT | MlockAllFlags::MCL_FUTURE)
        .map(|()| "memory locked".to_string())
        .map_err(|e| format!("mlockall: {e}"));
    let fifo = ThreadSchedulePolicy::Realtime(RealtimeThreadSchedulePolicy::Fifo);
    let scheduler = priority
        .clamp(1, 99)
        .try_into()
        .and_then(|p| {
            set_thread_priority_and_policy(
                thread_native_id(),
                ThreadPriority::Crossplatform(p),
                fifo,
            )
            .map_err(|e| format!("{e:?}"))
        })
        .map(|()| format!("SCHED_FIFO priority {priority}"))
        .map_err(|e| format!("SCHED_FIFO: {e}"));
    let me = Pid::from_raw(0);
    let allowed: Vec<usize> = sched_getaffinity(me)
        .map(|set| {
            (0..CpuSet::count())
                .filter(|&c| set.is_set(c).unwrap_or(false))
                .collect()
        })
        .unwrap_or_default();
    let cpu = cpu
        .or(allowed.last().copied())
        .ok_or_else(|| "sched_getaffinity gave no CPU".to_string())
        .and_then(|c| {
            let mut set = CpuSet::new();
            set.set(c)
                .and_then(|()| sched_setaffinity(me, &set))
                .map(|()| format!("pinned to CPU {c}"))
                .map_err(|e| format!("CPU {c}: {e}"))
        });
    RealTime {
        memory_locked: Granted::of(memory_locked),
        scheduler: Granted::of(scheduler),
        cpu: Granted::of(cpu),
    }
}

/// Elsewhere: nothing is asked for, and the report says so.
#[cfg(not(target_os = "linux"))]
pub fn enter(_priority: u8, _cpu: Option<usize>) -> RealTime {
    let no = || Granted {
        ok: false,
        what: "not on Linux".into(),
    };
    RealTime {
        memory_locked: no(),
        scheduler: no(),
        cpu: no(),
    }
}
