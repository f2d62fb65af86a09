<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS with unicast discovery to a fixed list of hosts (no multicast), e.g.
  for mixed Fast DDS / Cyclone DDS trials on lab WiFi. List every host that
  runs a swarm process (the ground station, each robot, the sim host).
  Give it to each process as its dds-config option or in FASTRTPS_DEFAULT_PROFILES_FILE.
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="swarm_peers" is_default_profile="true">
    <rtps>
      <builtin>
        <initialPeersList>
          <locator><udpv4><address>192.168.1.10</address></udpv4></locator>
          <locator><udpv4><address>192.168.1.21</address></udpv4></locator>
          <locator><udpv4><address>192.168.1.22</address></udpv4></locator>
        </initialPeersList>
      </builtin>
    </rtps>
  </participant>
</profiles>
