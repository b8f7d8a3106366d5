"""Task patterns: the seed paper's four and the robotic mission specification patterns."""
