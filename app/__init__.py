"""Desktop studio and command line: windows, actions and the wiring between executor, viewer and models."""
