<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <group id="Folder Repository, directory=, recursive=false, Auto-Update=false, version=2" prefer="public" xml:base="">
        <uri id="Automatically generated entry" name="http://purl.org/airet/test-tbox" uri="../mini-tbox.ttl"/>
    </group>
</catalog>
