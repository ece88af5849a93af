"""pymavlink, loaded once for the whole bridge: MAVLink 2 framing, the common dialect's messages and enums
(`mavlink`), and `mavutil`, which carries PX4's custom flight-mode numbers (PX4's own, not common.xml's).

Every MAVLink number in the bridge comes from here, none is copied by hand.
"""

import os

os.environ["MAVLINK20"] = "1"  # before pymavlink: MAVLink 2 framing (signing, extensions)

from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega  # ArduPilot's own messages (EKF_STATUS_REPORT), for its SITL
from pymavlink.dialects.v20 import common as mavlink

__all__ = ["ardupilotmega", "mavlink", "mavutil"]
