# Rules for the fakellm mock server (PyPI `fakellm`), used by tests/llm_fakellm.rs.
version: 1

defaults:
  fallback: deterministic_echo

rules:
  - name: agent_turn
    when:
      messages_contain: "Now do the following task."
    respond:
      content: "Action: Pickup('b1')"

  - name: greeting
    when:
      messages_contain: "hello"
    respond:
      content: "Hi there! This is a mock response from fakellm."
