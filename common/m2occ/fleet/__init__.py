"""The fleet's transport, shared by the service and the monitor: the Zenoh session (``zenoh``) and ROS 2
diagnostics in rmw_zenoh's format (``ros2``). The key space itself is the contract's (``m2occ.proto.keys``)."""
