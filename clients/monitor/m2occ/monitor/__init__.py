"""M²-Occ fleet monitor: aggregates the service's Zenoh events (``aggregate``), subscribes to them
(``zenoh_io``), and shows them as a terminal table (``tui``) and a small offline web page (``web``)."""
