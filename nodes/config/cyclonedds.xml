<?xml version="1.0" encoding="UTF-8"?>
<!-- huygens' shipped Cyclone DDS configuration (docs/ros2.md): everything stays on this machine. The loopback interface
     only, no multicast, participants found by unicast on 127.0.0.1 at the ports of participant indices
     0..MaxAutoParticipantIndex (one index per process and domain). huygens::nodes applies it with dds_create_domain
     when CYCLONEDDS_URI is not set; a ROS 2 process on this machine that should talk to huygens uses it too:
     export CYCLONEDDS_URI=file://$PWD/nodes/config/cyclonedds.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
