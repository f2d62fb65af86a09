<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS with unicast discovery to a fixed list of hosts (no multicast).
  Give it to each process as its dds-config option or as CYCLONEDDS_URI=file://$PWD/cyclonedds_peers.xml
  ParticipantIndex=auto is required for unicast discovery: each process on a
  host takes the next free index (and port). Peers are probed for indices
  0..MaxAutoParticipantIndex, so that bounds the processes per host (Cyclone's
  default is 9, i.e. about 10 processes); raised here for the sim host.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.1.10"/>
        <Peer address="192.168.1.21"/>
        <Peer address="192.168.1.22"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
