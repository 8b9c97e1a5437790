# autopilot: library and service (filled by its issue work)
