<library path="lib/libauriga_trailers_simulator_nodelet">
  <class name="auriga_trailers/Simulator" type="auriga_trailers::SimulatorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Simulated tractor with N trailers in a world: plant, /clock, odometry, hitch
      sensors, LMS 200, PTZ cameras, ground truth.</description>
  </class>
</library>
