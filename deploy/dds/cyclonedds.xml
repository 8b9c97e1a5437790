<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS 0.10 domain configuration of the flight services: loopback only, unicast
     discovery to 127.0.0.1 (no multicast leaves the host), short lease so that a killed
     service is noticed. Cyclone 0.10 reads no QoS from XML: the QoS of the two profiles are
     set in services/common/bus/cyclone/cyclone_bus.cpp make_qos(), mirroring
     fastdds_profiles.xml. -->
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
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>3s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
