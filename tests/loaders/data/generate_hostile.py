#!/usr/bin/env python3
"""Writes the regression files of GltfHostileTest.cpp (run from this folder): inputs
that crashed or hung the importer before their fix. Most hostile cases are built in
the test itself; these are the ones kept as files."""

# tinygltf parses "extras" recursively: nesting like this, 100000 levels deep, overflowed
# its stack. 300 levels are enough to check the nesting limit (256) refuses it.
n = 300
with open('deep_extras.gltf', 'w') as f:
    f.write('{"asset": {"version": "2.0"},\n "extras": {"nested": ' + '[' * n + ']' * n + '}}\n')
