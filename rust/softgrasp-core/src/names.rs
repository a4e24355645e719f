//! A table of names for an argument's values ([`Names`]): parsing, aliases, the allowed-name
//! list and the unknown-name error, from one table. A leaf module (it depends on
//! [`crate::error`] only); the model tables are in [`crate::model`], the profiles' in
//! [`crate::profile`].

use crate::error::{Error, Result};

/// One argument's names: canonical names with their values, in the order they are
/// documented, and aliases. Parsing, the allowed-name list and the unknown-name error all come
/// from the table.
#[derive(Debug)]
pub struct Names<T: 'static> {
    /// What the names name, as errors say it (`"grasp model"`).
    pub what: &'static str,
    /// The argument the names are passed as (`"model"`).
    pub argument: &'static str,
    /// `(name, value)`, canonical spellings.
    pub entries: &'static [(&'static str, T)],
    /// `(alias, canonical name)`.
    pub aliases: &'static [(&'static str, &'static str)],
}

impl<T: Copy + PartialEq> Names<T> {
    /// The value named `name` (canonical or alias), if any.
    pub fn get(&self, name: &str) -> Option<T> {
        let name = self
            .aliases
            .iter()
            .find(|(alias, _)| *alias == name)
            .map_or(name, |(_, canonical)| canonical);
        self.entries
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
    }

    /// The value named `name`.
    ///
    /// # Errors
    /// [`Error::Argument`] naming the allowed names: `unknown grasp model 'x': expected one of
    /// ('point', 'soft_finger', …)`.
    pub fn parse(&self, name: &str) -> Result<T> {
        self.get(name).ok_or_else(|| self.unknown(name))
    }

    /// The error for an unknown `name`.
    pub fn unknown(&self, name: &str) -> Error {
        Error::argument(
            self.argument,
            format!(
                "unknown {} '{name}': expected one of {}",
                self.what,
                self.expected()
            ),
        )
    }

    /// The canonical names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.entries.iter().map(|(n, _)| *n).collect()
    }

    /// The canonical name of `value` (the first entry with it).
    pub fn name_of(&self, value: T) -> Option<&'static str> {
        self.entries
            .iter()
            .find(|(_, v)| *v == value)
            .map(|(n, _)| *n)
    }

    /// The allowed names as a tuple literal, `('a', 'b')`, as error messages show them.
    pub fn expected(&self) -> String {
        let quoted: Vec<String> = self.entries.iter().map(|(n, _)| format!("'{n}'")).collect();
        format!("({})", quoted.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: Names<u8> = Names {
        what: "model",
        argument: "model",
        entries: &[("centre", 0), ("bottom", 2)],
        aliases: &[("center", "centre")],
    };

    #[test]
    fn names_parse_their_entries_and_aliases_and_list_the_rest() {
        assert_eq!(TABLE.parse("centre").unwrap(), 0);
        assert_eq!(TABLE.parse("center").unwrap(), 0);
        assert_eq!(TABLE.name_of(2), Some("bottom"));
        assert_eq!(TABLE.name_of(1), None);
        let e = TABLE.parse("top").unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown model 'top': expected one of ('centre', 'bottom')"
        );
        assert!(TABLE.get("Centre").is_none(), "names are case-sensitive");
    }
}
