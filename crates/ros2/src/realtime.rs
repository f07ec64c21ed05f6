//! `--realtime PRIORITY`: the node's threads under Linux's `SCHED_FIFO`, as ros2_control runs
//! its control loop, so a busy machine does not preempt the filter between a joint state and
//! its command. Set before the DDS participant starts, so its receive threads inherit it; the
//! background workers (cloud voxels, route regrowth) drop back to the normal policy
//! ([`background`]), so a re-plan cannot starve anything. Needs `CAP_SYS_NICE` (root, or
//! `ulimit -r`); without it the node refuses to start rather than run unpinned silently.

/// Puts the calling thread (and the threads it starts from now on) under `SCHED_FIFO` at
/// `priority` (1-99).
pub fn fifo(priority: i32) -> Result<(), String> {
    if !(1..=99).contains(&priority) {
        return Err(format!(
            "--realtime {priority}: a SCHED_FIFO priority is 1 to 99"
        ));
    }
    let param = libc::sched_param {
        sched_priority: priority,
    };
    // SAFETY: `param` is a valid sched_param for the duration of the call; pid 0 is this
    // thread.
    let rc = unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) };
    if rc != 0 {
        return Err(format!(
            "--realtime {priority}: sched_setscheduler(SCHED_FIFO) failed: {} (needs CAP_SYS_NICE: root, or an rtprio limit)",
            std::io::Error::last_os_error()
        ));
    }
    Ok(())
}

/// Puts the calling thread back under the normal policy (a background worker's first call).
/// Does nothing when the thread already is.
pub fn background() {
    let param = libc::sched_param { sched_priority: 0 };
    // SAFETY: as in `fifo`; failing to lower a thread's own priority leaves it as it was.
    unsafe {
        if libc::sched_getscheduler(0) == libc::SCHED_FIFO {
            libc::sched_setscheduler(0, libc::SCHED_OTHER, &param);
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_priority_out_of_range_is_refused_before_any_call() {
        assert!(super::fifo(0).unwrap_err().contains("1 to 99"));
        assert!(super::fifo(120).is_err());
        // the normal policy stays normal
        super::background();
    }
}
