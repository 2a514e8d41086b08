<library path="lib/liblaser_odom_nodelet">
  <class name="laser_odom/IcpOdometry" type="laser_odom::IcpOdometryNodelet"
         base_class_type="nodelet::Nodelet">
    <description>MRPT ICP laser odometry fused with wheel odometry; map->odom, /recorded_pose.</description>
  </class>
</library>
