# filled by the DDS layer work
