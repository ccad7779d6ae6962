#!/usr/bin/env python3
"""deep_folder.py BASE LENGTH [FILE...]: makes a folder below BASE whose absolute path is LENGTH characters long,
copies the files into it and prints its path. It gets there one folder at a time from the working folder, since
a path that long may be too long for the system to open whole (the grader's limit, PATH_LIMIT, is the system's)."""
import os
import shutil
import sys

base, length = os.path.abspath(sys.argv[1]), int(sys.argv[2])
files = [os.path.abspath(f) for f in sys.argv[3:]]
os.makedirs(base, exist_ok=True)
os.chdir(base)
here = base
while len(here) < length:
    part = "d" * min(200, length - len(here) - 1)
    os.makedirs(part, exist_ok=True)
    os.chdir(part)
    here += "/" + part
for f in files:
    shutil.copy(f, os.path.basename(f))
print(here)
