"""The sweep proposers' shared library (translation, loop, bridge_loop): the path and its frames, and the
cross-sections read along it."""
