# State of the ADAS transform, every control cycle (10 ms).
Header header
int8 direction           # +1 forward, -1 reverse, 0 none (standstill before the first command)
string leading_unit      # "tractor" forward, the last trailer's name in reverse
bool assist              # false: unaided baseline (wheel -> tractor directly)
float64 g_m              # [1/m] curvature limit of the leading unit now in force
float64 wheel_angle      # [rad]
float64 wheel_limit      # [rad] theta_m
float64 wheel_range      # [rad] the wheel's range from its controls (0: not stated, theta_m applies)
bool wheel_at_limit      # |wheel_angle| >= theta_m: the driver holds the wheel at or past its bound,
                         # g_s is held at +-g_m (not a fault up to wheel_range)
float64 pedal            # [0..1]
float64 v_s              # [m/s] speed set-point of the leading unit applied (magnitude)
float64 g_s              # [1/m] curvature set-point of the leading unit applied (driver's frame: + = left)
float64 cmd_v            # [m/s] tractor speed sent on /cmd_vel
float64 cmd_w            # [rad/s] tractor yaw rate sent on /cmd_vel
float64 saturation       # [0..1] factor applied to keep every track within its speed
float64[] hitch_angles   # [rad] beta_1..beta_N in use (the draw-wire's; the camera's for a hitch
                         # on the camera in degraded mode)
string hitch_source      # where they come from: "draw_wire", "camera" (at least one hitch on its
                         # camera, adas.hitch_disagree_action camera) or "none" (stopped for a
                         # hitch-sensing fault: stale, non-finite, out of range, stuck, disagreeing)
bool hitch_degraded      # one source set aside (adas.hitch_disagree_action): the speed is
                         # adas.degraded_speed_factor of the pedal's
string hitch_degraded_detail  # which hitch, which source set aside and why
float64[] hitch_limits   # [rad]
float64[] hitch_margins  # [rad] limit - |beta|
bool stopped             # a safety stop is in force (zero speed)
uint8 stop_reason        # one of the constants below
string stop_detail       # human-readable reason, e.g. "hitch_2 NaN"
float64 controls_age     # [s] age of the wheel/pedal data in use (older of stamp and arrival; -1: none)
float64 hitch_age        # [s] age of the hitch angles in use (likewise)
# Safety envelope (docs/safety_envelope.md): while envelope_active the envelope, not the driver,
# sets g_s (the wheel asks g_request) or limits v_s.
float64 g_request        # [1/m] what the wheel asks: g_m wheel_angle / wheel_limit
bool envelope_active
bool envelope_safe       # false: no admissible set-point (the plant left the model): speed limited
float64 g_lower          # [1/m] admissible set-points now: [g_lower, g_upper]
float64 g_upper
float64 wheel_lower      # [rad] wheel angles of g_lower and g_upper: the wheel's end stops
float64 wheel_upper
float64 predicted_margin # [rad] smallest predicted margin of g_s above limit - envelope margin - allowance (NaN: not running)
float64 envelope_speed_limit  # [m/s] leading-unit speed limit while recovering (inf: none)
int32 envelope_predictions    # closed-loop predictions run this cycle
float64 curvature_gain   # slip compensation (reverse): the set-point propagated is this x g_s
bool curvature_gain_at_limit  # the gain sits at its bound (adas.slip_limit)
uint8 OK = 0
uint8 WHEEL_STALE = 1
uint8 HITCH_STALE = 2
uint8 NON_FINITE_INPUT = 3
uint8 OUT_OF_RANGE_INPUT = 4
uint8 HITCH_AT_LIMIT = 5
uint8 SECOND_PUBLISHER = 6
uint8 WAITING_PEDAL_RELEASE = 7
uint8 NO_DIRECTION = 8
uint8 HITCH_STUCK = 9
uint8 ENVELOPE_STOP = 10
uint8 HITCH_DISAGREE = 11   # draw-wire and confident camera hitch angles disagree (stop_detail: which, both values)
