<library path="lib/libadas_haptics_nodelets">
  <class name="adas_haptics/AdasTransform" type="adas_haptics::AdasTransformNodelet" base_class_type="nodelet::Nodelet">
    <description>Driver controls + hitch angles -> /cmd_vel: curvature limits, virtual tractor, safety stops.</description>
  </class>
  <class name="adas_haptics/CameraHitch" type="adas_haptics::CameraHitchNodelet" base_class_type="nodelet::Nodelet">
    <description>Hitch angles from the hitch cameras' images (ArUco marker on each trailer) -> camera_hitch/hitch_angles, confidence in effort.</description>
  </class>
  <class name="adas_haptics/HapticWheel" type="adas_haptics::HapticWheelNodelet" base_class_type="nodelet::Nodelet">
    <description>Haptic steering wheel: simulated (1 kHz dynamics) or Linux evdev force feedback.</description>
  </class>
  <class name="adas_haptics/SimDriver" type="adas_haptics::SimDriverNodelet" base_class_type="nodelet::Nodelet">
    <description>Simulated driver: lane following, unaided baseline, or constant commands.</description>
  </class>
  <class name="adas_haptics/ImageCompressor" type="adas_haptics::ImageCompressorNodelet" base_class_type="nodelet::Nodelet">
    <description>JPEG copies of a camera image at a reduced rate, for recording.</description>
  </class>
  <class name="adas_haptics/ImageDecompressor" type="adas_haptics::ImageDecompressorNodelet" base_class_type="nodelet::Nodelet">
    <description>Raw images from JPEG copies (bag playback into RViz).</description>
  </class>
  <class name="adas_haptics/LatencyProbe" type="adas_haptics::LatencyProbeNodelet" base_class_type="nodelet::Nodelet">
    <description>Benchmark: wheel reading to /cmd_vel latency through an AdasTransform.</description>
  </class>
</library>
