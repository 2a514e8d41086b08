<library path="lib/libauriga_bringup_nodelets">
  <class name="auriga_bringup/ExperimentMonitor" type="auriga_bringup::ExperimentMonitorNodelet" base_class_type="nodelet::Nodelet">
    <description>Referee of a lane experiment: completed, jackknife, collision, left lane, safety stop.</description>
  </class>
</library>
