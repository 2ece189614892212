"""Runs the README's Python example as written: the first ```python block
after the heading "## From Python", from the repository's root."""

import os
import re
import sys
from pathlib import Path

readme = Path(sys.argv[1]).resolve()
text = readme.read_text()
section = text.split("\n## From Python", 1)
if len(section) != 2:
    sys.exit(f"{readme}: no section '## From Python'")
block = re.search(r"```python\n(.*?)```", section[1], re.S)
if block is None:
    sys.exit(f"{readme}: no python block in '## From Python'")
os.chdir(readme.parent)
exec(compile(block.group(1), f"{readme.name} (From Python)", "exec"), {"__name__": "__main__"})
print("python: the README's example ran")
