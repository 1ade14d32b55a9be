<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 configuration of every DDS test (CYCLONEDDS_URI=file://...): DDS stays on this
     machine. Only the loopback interface, no multicast, discovery by unicast to 127.0.0.1 alone.
     BIOAWARE_DDS_TAG (set by the test harness, empty otherwise) extends the domain id, so two
     test runs on the same machine and domain never discover each other. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <Tag>${BIOAWARE_DDS_TAG:-}</Tag>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
