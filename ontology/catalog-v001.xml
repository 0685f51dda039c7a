<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Protégé / OASIS XML catalog: resolves owl:imports IRIs to local files, so that nothing is
     fetched from the network. Airet's loader reads the catalog-v001.xml beside each loaded file. -->
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <uri id="Airet TBox (Turtle, canonical)" name="http://purl.org/airet/ontology" uri="airet.ttl"/>
</catalog>
