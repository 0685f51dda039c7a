<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Protégé / OASIS XML catalog for Tiago3's additions: resolves owl:imports to local files
     (never the network). Open tiago3.ttl in Protégé to see the whole store with the TBox. -->
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <uri id="Airet TBox" name="http://purl.org/airet/ontology" uri="../../ontology/airet.ttl"/>
    <uri id="AIR-lab store" name="http://purl.org/airet/airlab" uri="../airlab/airlab.ttl"/>
    <uri id="Tiago3 additions" name="http://purl.org/airet/airlab-tiago3" uri="tiago3.ttl"/>
    <uri id="Tiago3 robot" name="http://purl.org/airet/airlab-tiago3/robot" uri="robot.ttl"/>
    <uri id="Tiago3 priors" name="http://purl.org/airet/airlab-tiago3/priors" uri="priors.ttl"/>
    <uri id="Tiago3 actions" name="http://purl.org/airet/airlab-tiago3/actions" uri="actions.ttl"/>
    <uri id="Tiago3 store" name="http://purl.org/airet/airlab-tiago3/store" uri="store.ttl"/>
</catalog>
