<?xml version="1.0"?>
<!-- A joint names as child a link that already has a parent (fuzz_urdf found that urdfdom
     leaks on this; the loader must still exit 2). -->
<robot name="r">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="j3" type="fixed"><parent link="c"/><child link="b"/></joint>
</robot>
