<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Protégé / OASIS XML catalog for the RDF/XML copy of the TBox (generated from ../airet.ttl by
     scripts/make-rdfxml.sh). It lives apart from ontology/ so that `--kb ontology` reads the
     Turtle only. -->
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <uri id="Airet TBox" name="http://purl.org/airet/ontology" uri="airet.rdf"/>
</catalog>
