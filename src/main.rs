fn main() {
    // Output piped into a reader that stops early (`railsafe creep-table info F | head`): end
    // quietly like other Unix tools (SIGPIPE's default action) instead of Rust's ignored SIGPIPE
    // turning the next print into a "Broken pipe" panic.
    #[cfg(unix)]
    // SAFETY: sets a signal disposition before any thread starts; no handler code runs.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    std::process::exit(railsafe::cli::main());
}
