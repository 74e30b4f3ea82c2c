//! Checks on paths that come from the user or from files pvhpose reads back.

/// `pattern` (a file pattern or a relative path) stays inside the folder it names files
/// in: no leading `/`, no `..` component.
pub fn check_inside(flag: &str, pattern: &str) -> Result<(), String> {
    if pattern.starts_with('/') || pattern.split(['/', '\\']).any(|c| c == "..") {
        return Err(format!(
            "{flag} `{pattern}` leaves the folder it names files in; expected a path inside \
             it, without a leading `/` or a `..` component"
        ));
    }
    Ok(())
}
