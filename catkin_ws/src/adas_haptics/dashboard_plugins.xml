<library path="lib/libadas_haptics_dashboard">
  <class name="adas_haptics/Dashboard" type="adas_haptics::DashboardNodelet" base_class_type="nodelet::Nodelet">
    <description>Driver's dashboard: camera of the current direction + overlays (wheel, g_s/g_m, hitch margins, stop reason, predicted path), image_transport.</description>
  </class>
  <class name="adas_haptics/KeyboardDriver" type="adas_haptics::KeyboardDriverNodelet" base_class_type="nodelet::Nodelet">
    <description>A person drives from a terminal: arrow keys/WASD -> wheel/controls (spring back to centre, pedal, lever).</description>
  </class>
</library>
