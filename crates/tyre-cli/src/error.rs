//! Why a command failed, and the exit status that follows from it.

use tyre::steady::SteadyError;

/// Why a command failed; decides the exit status.
#[derive(Debug)]
pub enum Failure {
    /// Bad user input: a tyre file or preset name (exit status 2).
    User(tyre::TyreFileError),
    /// Bad user input found after parsing the command line (exit status 2).
    Usage(String),
    /// The steady solver refused or failed: exit status 2 for invalid input or an unsuitable
    /// tyre, 1 when it did not converge.
    Steady(SteadyError),
    /// Anything else (exit status 1).
    Other(anyhow::Error),
}

impl Failure {
    /// `e` with the context `cannot write PATH`.
    pub fn write(e: impl Into<anyhow::Error>, path: &std::path::Path) -> Self {
        Failure::Other(e.into().context(format!("cannot write {}", path.display())))
    }

    /// The exit status: 2 for bad input (command line, tyre files, preset names, inputs the
    /// steady solver rejects, tyres it cannot roll, states outside the model), 1 for anything else; `None` for a closed
    /// pipe (`tyre | head`), which is not worth a message.
    pub fn exit_status(&self) -> Option<u8> {
        match self {
            Failure::User(_) | Failure::Usage(_) => Some(2),
            Failure::Steady(e) => Some(if e.is_input_error() { 2 } else { 1 }),
            Failure::Other(e) => {
                let broken_pipe = e
                    .chain()
                    .filter_map(|c| c.downcast_ref::<std::io::Error>())
                    .any(|io| io.kind() == std::io::ErrorKind::BrokenPipe);
                (!broken_pipe).then_some(1)
            }
        }
    }
}

impl std::fmt::Display for Failure {
    /// The message printed after `error: ` (an `Other` error with its chain of causes).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::User(e) => write!(f, "{e}"),
            Failure::Usage(message) => f.write_str(message),
            Failure::Steady(e) => write!(f, "{e}"),
            Failure::Other(e) => write!(f, "{e:#}"),
        }
    }
}

impl From<SteadyError> for Failure {
    fn from(e: SteadyError) -> Self {
        Failure::Steady(e)
    }
}

impl From<tyre::TyreFileError> for Failure {
    fn from(e: tyre::TyreFileError) -> Self {
        Failure::User(e)
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Other(anyhow::Error::new(e).context("cannot write the output"))
    }
}

impl From<serde_json::Error> for Failure {
    fn from(e: serde_json::Error) -> Self {
        Failure::Other(anyhow::Error::new(e).context("cannot serialise the JSON output"))
    }
}
