<?xml version="1.0"?>
<package>
  <name>tiny_description</name>
  <version>0.0.1</version>
  <description>A one-finger test hand whose meshes are found through package:// URIs.</description>
</package>
