# Examples are added below as they land.
