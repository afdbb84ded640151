//! [`CommandLine`]: the command an interrupted command prints as the way to resume it
//! (`run`, `reproduce`, `optimize`): its own arguments that shape the outputs, then
//! `--out DIR --resume`, each word quoted for a POSIX shell where it needs it.

use std::fmt::Display;
use std::path::Path;

/// A `swarmslam` command line, built word by word.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CommandLine {
    words: Vec<String>,
}

impl CommandLine {
    /// `swarmslam SUBCOMMAND`.
    pub fn new(subcommand: &str) -> Self {
        Self {
            words: vec!["swarmslam".to_owned(), subcommand.to_owned()],
        }
    }

    /// Adds the positional argument `word`.
    pub fn arg(mut self, word: &str) -> Self {
        self.words.push(shell_word(word));
        self
    }

    /// Adds `flag VALUE` if there is a value.
    pub fn option(mut self, flag: &str, value: Option<impl Display>) -> Self {
        if let Some(value) = value {
            self.words.push(flag.to_owned());
            self.words.push(shell_word(&value.to_string()));
        }
        self
    }

    /// Adds the switch `flag` if `on`.
    pub fn switch(mut self, flag: &str, on: bool) -> Self {
        if on {
            self.words.push(flag.to_owned());
        }
        self
    }

    /// The line that resumes the command into `out`: its words, then `--out OUT --resume`.
    pub fn resume_into(self, out: &Path) -> String {
        self.option("--out", Some(out.display()))
            .switch("--resume", true)
            .words
            .join(" ")
    }
}

/// `word` as one POSIX shell word: as it is when that is safe, else single-quoted.
fn shell_word(word: &str) -> String {
    let plain = !word.is_empty()
        && word
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"/._-+=:,@".contains(&b));
    if plain {
        word.to_owned()
    } else {
        format!("'{}'", word.replace('\'', "'\\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_quoted_where_a_shell_needs_it() {
        let line = CommandLine::new("reproduce")
            .arg("p0")
            .option("--trials", Some("p3=1,p4=2"))
            .option("--seed", None::<u64>)
            .option("--scenarios", Some("my scenarios"))
            .switch("--json", true)
            .switch("--mcap", false)
            .resume_into(Path::new("it's/out"));
        assert_eq!(
            line,
            "swarmslam reproduce p0 --trials p3=1,p4=2 --scenarios 'my scenarios' --json \
             --out 'it'\\''s/out' --resume"
        );
        assert_eq!(shell_word(""), "''");
    }
}
