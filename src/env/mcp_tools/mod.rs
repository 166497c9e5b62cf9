//! MCP tools as basic actions (`--env git-tools`, `--env mcp --problem TASK.toml`): a task file
//! names an MCP server and the shell commands around an episode, the server's tools become the
//! basic actions, and every episode runs its own server in a fresh working directory.

pub mod client;
pub mod env;
pub mod task;
pub mod tools;

pub use client::{ServerFailure, Session};
pub use env::{McpToolsEnv, McpWorld};
pub use task::{McpTask, TaskError, TaskFile};
pub use tools::{map_tools, ListedTool, ToolAction};
