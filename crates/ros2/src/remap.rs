//! The ROS 2 command-line arguments the node takes after `--ros-args`, as `ros2 run` passes
//! them: `-r from:=to` / `--remap from:=to` for topics, `-r __node:=name` and
//! `-r __ns:=/namespace` for the node. Anything else (parameters, log levels) is an error
//! rather than silently ignored.

/// Topic remappings and the node's name and namespace.
#[derive(Clone, Debug, PartialEq)]
pub struct RosArgs {
    /// `(from, to)`, absolute names.
    pub remaps: Vec<(String, String)>,
    /// The node's name.
    pub node: String,
    /// The node's namespace (`/` by default).
    pub namespace: String,
}

impl Default for RosArgs {
    fn default() -> Self {
        RosArgs {
            remaps: Vec::new(),
            node: "safe_mra".to_string(),
            namespace: "/".to_string(),
        }
    }
}

/// `name` made absolute in `namespace` (a relative name is the namespace's).
fn absolute(name: &str, namespace: &str) -> String {
    if name.starts_with('/') {
        name.to_string()
    } else if namespace.ends_with('/') {
        format!("{namespace}{name}")
    } else {
        format!("{namespace}/{name}")
    }
}

impl RosArgs {
    /// Parses the arguments after `--ros-args` (up to a `--`, which ends them).
    pub fn parse(args: &[String]) -> Result<RosArgs, String> {
        let mut out = RosArgs::default();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "--" => break,
                "--ros-args" => {}
                "-r" | "--remap" => {
                    let rule = it
                        .next()
                        .ok_or_else(|| format!("{a} needs a rule from:=to"))?;
                    let (from, to) = rule
                        .split_once(":=")
                        .filter(|(f, t)| !f.is_empty() && !t.is_empty())
                        .ok_or_else(|| format!("remap rule {rule:?} is not from:=to"))?;
                    match from {
                        "__node" | "__name" => out.node = to.to_string(),
                        "__ns" => {
                            if !to.starts_with('/') {
                                return Err(format!("__ns:={to} must be absolute"));
                            }
                            out.namespace = to.to_string();
                        }
                        _ => out.remaps.push((from.to_string(), to.to_string())),
                    }
                }
                other => {
                    return Err(format!(
                        "ROS argument {other:?} is not supported (only -r/--remap rules)"
                    ));
                }
            }
        }
        Ok(out)
    }

    /// The topic `name` resolves to: the target of the first rule whose source names it (both
    /// made absolute in the node's namespace), else `name` itself.
    pub fn resolve(&self, name: &str) -> String {
        let name = absolute(name, &self.namespace);
        self.remaps
            .iter()
            .find(|(from, _)| absolute(from, &self.namespace) == name)
            .map(|(_, to)| absolute(to, &self.namespace))
            .unwrap_or(name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    #[test]
    fn remaps_resolve_absolute_and_relative_names() {
        let r = RosArgs::parse(&args(
            "-r /cmd_vel:=/base/cmd_vel --remap joint_states:=arm/joint_states -r __ns:=/robot1 -r __node:=filter",
        ))
        .unwrap();
        assert_eq!(r.node, "filter");
        assert_eq!(r.namespace, "/robot1");
        assert_eq!(r.resolve("/cmd_vel"), "/base/cmd_vel");
        assert_eq!(r.resolve("/odom"), "/odom");
        // a relative rule is the namespace's: it names /robot1/joint_states, not /joint_states
        assert_eq!(r.resolve("/joint_states"), "/joint_states");
        assert_eq!(r.resolve("joint_states"), "/robot1/arm/joint_states");
    }

    #[test]
    fn unsupported_arguments_are_refused() {
        assert!(RosArgs::parse(&args("-p rate:=100")).is_err());
        assert!(RosArgs::parse(&args("-r cmd_vel")).is_err());
        assert!(RosArgs::parse(&args("-r")).is_err());
        assert!(RosArgs::parse(&args("-r __ns:=relative")).is_err());
        assert_eq!(
            RosArgs::parse(&args("-- -p x")).unwrap(),
            RosArgs::default()
        );
    }
}
