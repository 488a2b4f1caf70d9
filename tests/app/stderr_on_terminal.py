#!/usr/bin/env python3
"""stderr_on_terminal.py OUT COMMAND...: runs COMMAND with its stderr on a pseudo-terminal (stdin from
/dev/null, stdout into the file OUT) and copies what the terminal received to this script's stdout; exits
with the command's status. For tests of what a command shows on a terminal only."""
import os
import pty
import subprocess
import sys


def main():
    out_path, command = sys.argv[1], sys.argv[2:]
    master, slave = pty.openpty()
    with open(out_path, "wb") as out:
        child = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=out, stderr=slave)
    os.close(slave)
    received = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO once the child has closed its end
            break
        if not chunk:
            break
        received += chunk
    status = child.wait()
    sys.stdout.buffer.write(received)
    sys.exit(status if status >= 0 else 128 - status)


if __name__ == "__main__":
    main()
