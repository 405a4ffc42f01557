<?xml version="1.0"?>
<hand name="x"/>
