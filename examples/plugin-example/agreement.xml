<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-0000000000b1" rootId="1000000">
 <object type="FactorGraph" name="agreement" id="1000001">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="a" id="1000002">
   <section class="Node">
    <point name="position" x="-90" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">3</int>
    <bool name="observed">true</bool>
    <doubles name="evidence">0.25 0 0.75</doubles>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="b" id="1000003">
   <section class="Node">
    <point name="position" x="90" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">3</int>
    <bool name="observed">false</bool>
    <doubles name="evidence">1 1 1</doubles>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="AgreementNode" name="same" id="1000004">
   <section class="Node">
    <point name="position" x="0" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000002"/>
    <reference name="variable1" id="1000003"/>
    <ints name="shape">3 3</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="SineWaveSource" name="wave" id="1000010">
  <section class="DataModel">
   <double name="stepSeconds">0.125</double>
  </section>
  <section class="SineWaveSource">
   <double name="frequency">1</double>
   <double name="amplitude">2</double>
   <int name="steps">8</int>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
